// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/field/ground_truth.h"

#include <memory>

#include "active_jammer_localization/world/scenario.h"
#include "active_jammer_localization/world/scenario_yaml.h"
#include "active_jammer_localization/world/world_model.h"

namespace active_jammer_localization
{
namespace field
{
namespace
{
/** One jammer mapping; `key` is its name in messages ("jammer" or "jammers[k]"). */
Jammer readJammer(const world::ScenarioYaml& yaml, const YAML::Node& node, const std::string& key,
                  std::vector<std::string>& warnings)
{
  if (!node.IsMap())
    yaml.fail(node, key, "expected a mapping with position, tx_power_dbm, frequency_hz");
  Jammer j;
  if (!node["position"])
    yaml.fail(node, key + ".position", "missing");
  const std::vector<double> p = yaml.readList(node["position"], key + ".position", 3);
  j.position = {{p[0], p[1], p[2]}};
  if (node["tx_power_dbm"])
    j.tx_power_dbm = yaml.readDouble(node["tx_power_dbm"], key + ".tx_power_dbm");
  if (node["frequency_hz"])
  {
    j.frequency_hz = yaml.readDouble(node["frequency_hz"], key + ".frequency_hz");
    if (j.frequency_hz <= 0.0)
      yaml.fail(node["frequency_hz"], key + ".frequency_hz", "must be positive");
  }
  yaml.warnUnknown(node, key + ".", {"position", "tx_power_dbm", "frequency_hz"}, warnings);
  return j;
}
}  // namespace

GroundTruth GroundTruth::read(const std::string& dir_or_yaml)
{
  const world::ScenarioYaml yaml(dir_or_yaml);
  const YAML::Node& root = yaml.root();
  GroundTruth t;
  t.file_ = yaml.file();
  const YAML::Node one = root["jammer"];
  const YAML::Node many = root["jammers"];
  if (one && many)
    yaml.fail(many, "jammers", "give either 'jammer' (one) or 'jammers' (a list), not both");
  if (one)
    t.jammers_.push_back(readJammer(yaml, one, "jammer", t.warnings_));
  if (many)
  {
    if (!many.IsSequence())
      yaml.fail(many, "jammers", "expected a list of jammer mappings ([] for none)");
    for (std::size_t k = 0; k < many.size(); ++k)
      t.jammers_.push_back(readJammer(yaml, many[k], "jammers[" + std::to_string(k) + "]", t.warnings_));
  }
  t.declares_jammers_ = one || many;
  if (root["field"])
    t.field_path_ = yaml.resolvePath(root["field"], "field");
  return t;
}

GroundTruth GroundTruth::load(const world::WorldModel& world, NanInFree nan_in_free)
{
  GroundTruth t = read(world.scenario().file);
  if (!t.field_path_.empty())
    t.field_ = std::make_shared<const FieldMap>(FieldMap::load(t.field_path_, world.geometry(), world.obstacleMask(),
                                                               nan_in_free, world.scenario().measurement.floor_dbm));
  return t;
}

const Jammer& GroundTruth::firstJammer() const
{
  if (jammers_.empty())
    throw world::ScenarioError(file_ + ": key 'jammer': missing (the scenario gives no jammer position)");
  return jammers_.front();
}

const FieldMapConstPtr& GroundTruth::field() const
{
  if (!field_)
    throw world::ScenarioError(file_ + (field_path_.empty() ? ": key 'field': missing (no true field to simulate from)"
                                                            : ": key 'field': the field was not loaded"));
  return field_;
}

}  // namespace field
}  // namespace active_jammer_localization
