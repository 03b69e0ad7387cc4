#include "trial_runner.h"

#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "igmpc/logging.h"

namespace igmpc::cli {
namespace {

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

std::string clockText(double seconds) {
  const long whole = static_cast<long>(seconds + 0.5);
  char text[32];
  std::snprintf(text, sizeof(text), "%ldm%02lds", whole / 60, whole % 60);
  return text;
}

}  // namespace

TrialRunner::TrialRunner(std::string csv_path, std::vector<std::string> label_columns,
                         std::vector<std::string> metric_columns, const std::string& settings)
    : csv_path_(std::move(csv_path)),
      label_columns_(std::move(label_columns)),
      metric_columns_(std::move(metric_columns)) {
  checkSettings(settings);
  loadExisting();
}

void TrialRunner::checkSettings(const std::string& settings) const {
  const std::filesystem::path csv(csv_path_);
  const std::filesystem::path path = csv.parent_path() / "settings.txt";
  std::ifstream existing(path);
  if (!existing) {
    if (std::filesystem::exists(csv)) {
      log()->warn(
          "{}: no settings.txt beside it (an older run); its trials are reused as they "
          "are and these settings recorded",
          csv_path_);
    }
    if (csv.has_parent_path()) std::filesystem::create_directories(csv.parent_path());
    std::ofstream created(path);
    created << settings;
    if (!created) throw std::runtime_error(path.string() + ": cannot write");
    return;
  }
  std::stringstream stored;
  stored << existing.rdbuf();
  if (stored.str() == settings) return;
  std::istringstream was(stored.str()), now(settings);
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
  std::ifstream file(csv_path_);
  if (!file) {
    std::filesystem::path path(csv_path_);
    if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
    std::ofstream created(csv_path_);
    created << headerLine(label_columns_, metric_columns_) << '\n';
    if (!created) throw std::runtime_error(csv_path_ + ": cannot write");
    return;
  }
  std::string line;
  std::getline(file, line);
  if (line != headerLine(label_columns_, metric_columns_)) {
    throw std::runtime_error(csv_path_ + ": has another header (" + line +
                             "); remove it or choose another --out to start afresh");
  }
  int line_number = 1;
  while (std::getline(file, line)) {
    ++line_number;
    const std::vector<std::string> cells = splitCsvLine(line);
    if (cells.size() != label_columns_.size() + metric_columns_.size()) {
      log()->warn("{}:{}: incomplete row ignored (interrupted write?); that trial runs again",
                  csv_path_, line_number);
      continue;
    }
    TrialRow row;
    row.labels.assign(cells.begin(), cells.begin() + label_columns_.size());
    for (std::size_t i = label_columns_.size(); i < cells.size(); ++i) {
      row.metrics.push_back(std::stod(cells[i]));
    }
    done_[row.labels] = row;
  }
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
  std::FILE* file = std::fopen(csv_path_.c_str(), "a");
  if (file == nullptr) throw std::runtime_error(csv_path_ + ": cannot append");
  std::fwrite(line.data(), 1, line.size(), file);
  std::fflush(file);
  std::fclose(file);
}

std::vector<TrialRow> TrialRunner::run(const std::vector<TrialSpec>& trials,
                                       const TrialFunction& function, int jobs,
                                       const std::string& experiment_name) {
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
                csv_path_);
  }
  std::atomic<std::size_t> next{0};
  std::size_t finished = 0;
  std::mutex mutex;
  std::exception_ptr failure;
  const auto start = std::chrono::steady_clock::now();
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
      appendRow(row);
      rows[index] = row;
      ++finished;
      const double elapsed =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const double eta = elapsed / finished * (pending.size() - finished);
      log()->info("{}: {}/{} trials done, elapsed {}, ETA {}", experiment_name, reused + finished,
                  total, clockText(elapsed), clockText(eta));
    }
  };
  std::vector<std::thread> threads;
  for (int j = 0; j < std::max(1, jobs); ++j) threads.emplace_back(worker);
  for (std::thread& thread : threads) thread.join();
  if (failure) std::rethrow_exception(failure);
  return rows;
}

}  // namespace igmpc::cli
