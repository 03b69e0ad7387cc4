// SPDX-License-Identifier: Apache-2.0
#include "igmpc/experiments/trial_runner.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "igmpc/logging.h"
#include "igmpc/report/text_escaping.h"
#include "igmpc/report/text_file.h"
#include "igmpc/scenario/input_file.h"

namespace igmpc::experiments {
namespace {

/// Largest results.csv or settings.txt read: far beyond any experiment's (100 bytes a trial).
constexpr std::size_t kMaxExperimentFileBytes = std::size_t{1} << 30;

std::vector<std::string> splitCsvLine(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream stream(line);
  std::string cell;
  while (std::getline(stream, cell, ',')) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

std::string headerLine(const std::vector<std::string>& labels,
                       const std::vector<std::string>& metrics) {
  std::string line;
  for (const std::string& column : labels) line += (line.empty() ? "" : ",") + column;
  for (const std::string& column : metrics) line += "," + column;
  return line;
}

std::string systemError(int error_number) { return std::strerror(error_number); }

/// Writes all of `text` at the end of the file open with O_APPEND; returns 0 or the errno.
int writeAll(int descriptor, const std::string& text) {
  std::size_t written = 0;
  while (written < text.size()) {
    const ssize_t count = ::write(descriptor, text.data() + written, text.size() - written);
    if (count < 0 && errno == EINTR) continue;
    if (count < 0) return errno;
    written += static_cast<std::size_t>(count);
  }
  return 0;
}

/// `cell` as a number if all of it is one (what %.17g wrote, nan and inf included).
bool parseNumber(const std::string& cell, double* value) {
  const char* end = cell.data() + cell.size();
  const auto [stop, error] = std::from_chars(cell.data(), end, *value);
  return !cell.empty() && error == std::errc() && stop == end;
}

/// Makes the directory entry of a file just created in `directory` durable.
void syncDirectory(const std::filesystem::path& directory) {
  const int descriptor =
      ::open(directory.empty() ? "." : directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (descriptor < 0) return;
  ::fsync(descriptor);
  ::close(descriptor);
}

}  // namespace

TrialRunner::TrialRunner(std::string csv_path, std::vector<std::string> label_columns,
                         std::vector<std::string> metric_columns, const std::string& settings)
    : csv_path_(std::move(csv_path)),
      label_columns_(std::move(label_columns)),
      metric_columns_(std::move(metric_columns)) {
  try {
    lockDirectory();
    checkSettings(settings);
    loadExisting();
    // Open once for the whole run: a directory that cannot take rows is refused before the first
    // trial runs, not after it.
    csv_descriptor_ = ::open(csv_path_.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
    if (csv_descriptor_ < 0) {
      throw std::runtime_error(csv_path_ + ": cannot open for appending: " + systemError(errno));
    }
  } catch (...) {
    if (csv_descriptor_ >= 0) ::close(csv_descriptor_);
    if (lock_descriptor_ >= 0) ::close(lock_descriptor_);
    throw;
  }
}

TrialRunner::~TrialRunner() {
  if (csv_descriptor_ >= 0) ::close(csv_descriptor_);
  if (lock_descriptor_ >= 0) ::close(lock_descriptor_);  // Releases the lock.
}

void TrialRunner::lockDirectory() {
  const std::filesystem::path directory = std::filesystem::path(csv_path_).parent_path();
  std::error_code error;
  if (!directory.empty()) std::filesystem::create_directories(directory, error);
  if (error) throw std::runtime_error(directory.string() + ": cannot create: " + error.message());
  const std::string lock = (directory / "experiment.lock").string();
  lock_descriptor_ = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (lock_descriptor_ < 0) throw std::runtime_error(lock + ": cannot open: " + systemError(errno));
  if (::flock(lock_descriptor_, LOCK_EX | LOCK_NB) != 0) {
    const int error_number = errno;
    if (error_number != EWOULDBLOCK) {
      throw std::runtime_error(lock + ": cannot lock: " + systemError(error_number));
    }
    char holder[32] = {};
    const ssize_t count = ::pread(lock_descriptor_, holder, sizeof(holder) - 1, 0);
    std::string pid = count > 0 ? std::string(holder, static_cast<std::size_t>(count)) : "";
    while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' ')) pid.pop_back();
    throw std::runtime_error(
        (directory.empty() ? std::string(".") : directory.string()) + ": another igmpc experiment" +
        (pid.empty() ? "" : " (pid " + pid + ")") + " is writing into this directory (it holds " +
        lock + "); wait for it to finish or choose another --out");
  }
  // Who holds it, for the message above; nothing depends on it.
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(lock_descriptor_, 0) == 0) {
    [[maybe_unused]] const ssize_t ignored = ::pwrite(lock_descriptor_, pid.data(), pid.size(), 0);
  }
}

void TrialRunner::checkSettings(const std::string& settings) const {
  const std::filesystem::path csv(csv_path_);
  const std::filesystem::path path = csv.parent_path() / "settings.txt";
  if (!std::filesystem::exists(path)) {
    if (std::filesystem::exists(csv)) {
      log()->warn(
          "{}: no settings.txt beside it (an older run); its trials are reused as they "
          "are and these settings recorded",
          report::escapeForTerminal(csv_path_));
    }
    writeTextFile(path.string(), settings);
    return;
  }
  const std::string stored =
      readInputFile(path.string(), kMaxExperimentFileBytes, "an experiment's settings.txt");
  if (stored == settings) return;
  std::istringstream was(stored), now(settings);
  std::string was_line, now_line;
  int line = 0;
  while (true) {
    ++line;
    const bool more_was = static_cast<bool>(std::getline(was, was_line));
    const bool more_now = static_cast<bool>(std::getline(now, now_line));
    if (!more_was) was_line = "(end)";
    if (!more_now) now_line = "(end)";
    if (was_line != now_line || (!more_was && !more_now)) break;
  }
  throw std::runtime_error(path.string() + ":" + std::to_string(line) +
                           ": these trials were run with other settings (was: " + was_line +
                           "; now: " + now_line +
                           "); choose another --out, or remove the directory to start afresh");
}

void TrialRunner::loadExisting() {
  const std::string header = headerLine(label_columns_, metric_columns_);
  if (!std::filesystem::exists(csv_path_)) {
    writeTextFile(csv_path_, header + '\n');
    syncDirectory(std::filesystem::path(csv_path_).parent_path());
    return;
  }
  const std::string text = readInputFile(csv_path_, kMaxExperimentFileBytes, "results.csv");
  const std::size_t header_end = text.find('\n');
  if (text.substr(0, header_end) != header) {
    throw std::runtime_error(csv_path_ + ": has another header (" + text.substr(0, header_end) +
                             "); remove it or choose another --out to start afresh");
  }
  if (header_end == std::string::npos) {
    // The header alone, without its newline: a row appended now would be glued onto it.
    writeTextFile(csv_path_, header + '\n');
    return;
  }
  std::map<std::vector<std::string>, int> line_of;
  std::size_t start = header_end + 1;
  int line_number = 1;
  while (start < text.size()) {
    ++line_number;
    const std::size_t end = text.find('\n', start);
    const bool last = end == std::string::npos || end + 1 == text.size();
    const std::string line = text.substr(start, end == std::string::npos ? end : end - start);
    // What is wrong with the row, if anything. Rows are written whole with their newline, so a
    // row without one was cut by an interrupted write, however complete it looks.
    std::string problem;
    TrialRow row;
    const std::vector<std::string> cells = splitCsvLine(line);
    if (end == std::string::npos) {
      problem = "no end of line (cut short)";
    } else if (cells.size() != label_columns_.size() + metric_columns_.size()) {
      problem = std::to_string(cells.size()) + " cells, expected " +
                std::to_string(label_columns_.size() + metric_columns_.size());
    } else {
      row.labels.assign(cells.begin(), cells.begin() + label_columns_.size());
      for (std::size_t i = label_columns_.size(); i < cells.size() && problem.empty(); ++i) {
        double value = 0.0;
        if (!parseNumber(cells[i], &value)) {
          problem =
              metric_columns_[i - label_columns_.size()] + " '" + cells[i] + "' is not a number";
        }
        row.metrics.push_back(value);
      }
    }
    if (!problem.empty()) {
      if (!last) {
        throw std::runtime_error(
            csv_path_ + ":" + std::to_string(line_number) + ": damaged row (" + problem +
            ") before the last row: not from an interrupted write, so it is not set aside by "
            "itself; correct or delete that line to resume");
      }
      setAsideDamagedLastRow(text, start, line_number, problem);
      break;
    }
    const auto [seen, inserted] = line_of.emplace(row.labels, line_number);
    if (!inserted) {
      throw std::runtime_error(csv_path_ + ":" + std::to_string(line_number) +
                               ": the trial of this row is also at line " +
                               std::to_string(seen->second) +
                               " (two experiments wrote here at once?); delete one to resume");
    }
    done_[row.labels] = row;
    start = end + 1;
  }
}

void TrialRunner::setAsideDamagedLastRow(const std::string& text, std::size_t offset,
                                         int line_number, const std::string& problem) {
  // First keep it, then cut it off: if this stops half-way, the row is kept twice, never lost.
  const std::string side = csv_path_ + ".damaged";
  std::string row = text.substr(offset);
  if (row.empty() || row.back() != '\n') row += '\n';
  const int descriptor = ::open(side.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
  if (descriptor < 0) throw std::runtime_error(side + ": cannot open: " + systemError(errno));
  int error_number = writeAll(descriptor, row);
  if (error_number == 0 && ::fsync(descriptor) != 0) error_number = errno;
  ::close(descriptor);
  if (error_number != 0) {
    throw std::runtime_error(side + ": cannot write: " + systemError(error_number));
  }
  if (::truncate(csv_path_.c_str(), static_cast<off_t>(offset)) != 0) {
    throw std::runtime_error(csv_path_ +
                             ": cannot cut off its damaged last row: " + systemError(errno));
  }
  // The problem quotes the file's own bytes, the paths come from --out: both escaped.
  log()->warn("{}:{}: damaged last row ({}) moved to {}; its trial runs again",
              report::escapeForTerminal(csv_path_), line_number, report::escapeForTerminal(problem),
              report::escapeForTerminal(side));
}

void TrialRunner::appendRow(const TrialRow& row) {
  std::string line;
  for (const std::string& label : row.labels) line += (line.empty() ? "" : ",") + label;
  for (double metric : row.metrics) {
    char text[40];
    std::snprintf(text, sizeof(text), ",%.17g", metric);
    line += text;
  }
  line += '\n';
  const off_t before = ::lseek(csv_descriptor_, 0, SEEK_END);
  int error_number = writeAll(csv_descriptor_, line);
  if (error_number == 0 && ::fsync(csv_descriptor_) != 0) error_number = errno;
  if (error_number != 0) {
    // A full disk takes part of a row: cut it off again, so the file ends with a whole row.
    if (before >= 0) {
      [[maybe_unused]] const int ignored = ::ftruncate(csv_descriptor_, before);
    }
    throw std::runtime_error(csv_path_ + ": cannot append a row: " + systemError(error_number) +
                             "; the trials not in it run again when the same command resumes");
  }
}

std::vector<TrialRow> TrialRunner::run(const std::vector<TrialSpec>& trials,
                                       const TrialFunction& function, int jobs,
                                       const std::string& experiment_name,
                                       const Progress& progress) {
  std::vector<TrialRow> rows(trials.size());
  std::vector<std::size_t> pending;
  for (std::size_t i = 0; i < trials.size(); ++i) {
    if (auto it = done_.find(trials[i].labels); it != done_.end()) {
      rows[i] = it->second;
    } else {
      pending.push_back(i);
    }
  }
  const std::size_t total = trials.size();
  const std::size_t reused = total - pending.size();
  if (reused > 0) {
    log()->info("{}: {} of {} trials already in {}, resuming", experiment_name, reused, total,
                report::escapeForTerminal(csv_path_));
  }
  std::atomic<std::size_t> next{0};
  std::size_t finished = 0;
  std::mutex mutex;
  std::exception_ptr failure;
  // Nothing escapes a worker: the first failure stops the others and is thrown by run().
  auto worker = [&]() {
    while (true) {
      const std::size_t slot = next.fetch_add(1);
      if (slot >= pending.size()) return;
      {
        std::lock_guard lock(mutex);
        if (failure) return;
      }
      const std::size_t index = pending[slot];
      TrialRow row;
      row.labels = trials[index].labels;
      try {
        row.metrics = function(trials[index]);
      } catch (...) {
        std::lock_guard lock(mutex);
        if (!failure) failure = std::current_exception();
        return;
      }
      std::lock_guard lock(mutex);
      if (failure) return;
      try {
        appendRow(row);
      } catch (...) {
        failure = std::current_exception();
        return;
      }
      rows[index] = row;
      ++finished;
      if (progress) progress(static_cast<int>(reused + finished), static_cast<int>(total));
    }
  };
  std::vector<std::thread> threads;
  for (int j = 0; j < std::max(1, jobs); ++j) threads.emplace_back(worker);
  for (std::thread& thread : threads) thread.join();
  if (failure) std::rethrow_exception(failure);
  return rows;
}

}  // namespace igmpc::experiments
