// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_ROS_READING_LOG_H
#define ACTIVE_JAMMER_LOCALIZATION_ROS_READING_LOG_H

#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "active_jammer_localization/world/reading.h"

namespace active_jammer_localization
{
/** @brief One entry of a reading log: an accepted reading, a model update, or a reset. */
struct LogEvent
{
  enum class Type
  {
    kReading,  //!< "R,time_s,x,y,rss_dbm,variance" (map frame, metres, dBm, dB^2; variance nan = nominal)
    kUpdate,   //!< "U,<count>": the oldest <count> readings not yet ingested were (JammerLocalizer::update() +
               //!< acquire()); "U" (count -1, format 1): all of them
    kReset     //!< "X": the model was reset; earlier events no longer count
  };
  Type type = Type::kReading;
  world::Reading reading;  //!< kReading only
  /** @brief kUpdate: readings the update ingested, the oldest not yet ingested first (gp_mapper queues readings
   *         while an update runs, so an update mark may follow readings of the next batch); -1 = all of them. */
  long count = -1;
};

/** @brief A parsed log or save file: its events and the `# state <key> <value>` lines of a save file. */
struct LogContents
{
  std::vector<LogEvent> events;
  std::map<std::string, std::string> state;
  /** @brief Non-empty when the last line had no newline (a crash or power cut mid-write): that line was skipped and
   *         this says which ("file:line: ..."). */
  std::string truncated_tail;
};

/**
 * @brief Append-only reading log of gp_mapper (format `ajl-reading-log/2`, CSV, one event per line, doubles
 *        written with 17 significant digits so a replay reproduces the model bit for bit). Format 2 adds the count
 *        to the update mark (`U,<count>`); files of format 1 (`U` = every reading not yet ingested) read the same.
 *
 * Every line is flushed when written, so a crash loses nothing that was accepted. The same format (plus
 * `# state` lines) is the ~save file; replaying either with its update marks rebuilds the same model.
 */
class ReadingLog
{
public:
  ReadingLog() = default;
  ~ReadingLog();
  ReadingLog(const ReadingLog&) = delete;
  ReadingLog& operator=(const ReadingLog&) = delete;

  /**
   * @brief Open (append) the log file, creating it and its directory when missing; writes the header to a new file.
   *
   * An incomplete last line (no newline: the process died mid-write) is cut off first, so the next event starts on
   * a line of its own; read() skips such a line the same way.
   * @return the bytes cut off (0 when the file ended with a newline)
   * @throw std::runtime_error naming the path when it cannot be opened
   */
  std::size_t open(const std::string& path);
  bool isOpen() const { return file_ != nullptr; }
  const std::string& path() const { return path_; }
  void close();

  /** @brief Append one event and flush. @return true when the line was written and flushed; false when the log is
   *          not open (no-op) or the write failed (disk full, ...) */
  bool append(const LogEvent& event);

  /** @brief One event as its log line (no newline). */
  static std::string format(const LogEvent& event);
  /**
   * @brief Read a log or save file. A last line without a newline is incomplete (even when it parses, a field may
   *        be cut short): it is skipped and named in LogContents::truncated_tail.
   * @throw std::runtime_error naming the file and line on a missing file or a malformed (complete) line
   */
  static LogContents read(const std::string& path);
  /**
   * @brief Write a save file: the header, `# state <key> <value>` lines, then the events.
   * @throw std::runtime_error naming the path when it cannot be written
   */
  static void write(const std::string& path, const std::vector<LogEvent>& events,
                    const std::map<std::string, std::string>& state);
  /** @brief The events after the last reset (what a model built from the log contains). */
  static std::vector<LogEvent> sinceLastReset(const std::vector<LogEvent>& events);

private:
  std::FILE* file_ = nullptr;
  std::string path_;
};

}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_ROS_READING_LOG_H
