// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/evaluation/eval_scenario.h"

#include <algorithm>
#include <filesystem>

#include "active_jammer_localization/world/scenario.h"

namespace active_jammer_localization
{
namespace evaluation
{
std::unique_ptr<EvalScenario> EvalScenario::load(const std::string& dir,
                                                   const std::optional<double>& noise_variance_db2)
{
  auto s = std::make_unique<EvalScenario>();
  world::WorldParams wp;
  wp.build_octree = false;
  s->world = world::WorldModel::load(dir, wp);
  s->truth = field::GroundTruth::load(s->world, field::NanInFree::kFloor);
  const field::FieldMapConstPtr& f = s->truth.field();  // throws naming key 'field' when there is none
  if (!s->truth.declaresJammers())
    throw world::ScenarioError(s->truth.file() +
                               ": key 'jammer' (or 'jammers'): required for evaluation (the metrics' ground truth)");
  field::MeasurementParams mp = field::MeasurementParams::fromScenario(s->world.scenario().measurement);
  if (noise_variance_db2)
    mp.noise_variance = *noise_variance_db2;
  // Trials read through their own generator (TrialRunner); the simulator's internal one is never used.
  s->simulator = std::make_unique<field::MeasurementSimulator>(f, mp, 0u);
  s->name = s->world.scenario().name;
  if (s->name.empty())
    s->name = std::filesystem::path(dir).filename().string();
  std::replace(s->name.begin(), s->name.end(), ',', '_');  // the name is a CSV field
  return s;
}

}  // namespace evaluation
}  // namespace active_jammer_localization
