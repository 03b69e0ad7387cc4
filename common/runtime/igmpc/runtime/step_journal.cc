// SPDX-License-Identifier: Apache-2.0
#include "igmpc/runtime/step_journal.h"

#include <cstdio>
#include <filesystem>
#include <sstream>

#include "igmpc/logging.h"

namespace igmpc::runtime {
namespace {

std::string header(const std::string& kind, std::uint64_t mission_tag) {
  char tag[17];
  std::snprintf(tag, sizeof tag, "%016llx", static_cast<unsigned long long>(mission_tag));
  return "igmpc " + kind + " journal 1, mission " + tag;
}

std::string wholeFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream whole;
  whole << in.rdbuf();
  return whole.str();
}

}  // namespace

StepJournal::StepJournal(std::string path, std::string kind, std::uint64_t mission_tag, bool resume)
    : path_(std::move(path)), kind_(std::move(kind)) {
  const std::string expected = header(kind_, mission_tag);
  const std::string text = wholeFile(path_);
  const bool ours = text.compare(0, expected.size() + 1, expected + '\n') == 0;
  const bool keep = resume && ours;
  if (keep) {
    readBack(text, expected.size() + 1);
  } else if (!text.empty() && !ours) {
    setAside();
  }
  out_.open(path_, keep ? std::ios::app : std::ios::trunc);
  if (!keep) out_ << expected << '\n' << std::flush;
  if (!out_) {
    ++failed_writes_;
    log()->error("{}: cannot write its journal {}: its record would not survive a restart", kind_,
                 path_);
  }
}

void StepJournal::readBack(const std::string& text, std::size_t begin) {
  int number = 1;
  while (begin < text.size()) {
    ++number;
    const std::size_t end_of_line = text.find('\n', begin);
    if (end_of_line == std::string::npos) {
      // Cut by a kill mid-write: that step is taken up again from elsewhere, and the fragment
      // is removed so that the next line appended does not glue onto it.
      std::error_code error;
      std::filesystem::resize_file(path_, begin, error);
      log()->warn("{}: {}:{}: the last journal line is cut; ignored{}", kind_, path_, number,
                  error ? " (cannot remove it: " + error.message() + ")" : " and removed");
      break;
    }
    std::istringstream line(text.substr(begin, end_of_line - begin));
    int step = -1;
    std::string payload;
    if (line >> step && step >= 0 && std::getline(line >> std::ws, payload) && !payload.empty()) {
      steps_[step] = payload;
    } else {
      log()->warn("{}: {}:{}: unreadable journal line ignored", kind_, path_, number);
    }
    begin = end_of_line + 1;
  }
  log()->info("{}: {} steps read back from its journal {}", kind_, steps_.size(), path_);
}

void StepJournal::setAside() const {
  // Nothing lost: another mission's journal is renamed, not overwritten.
  std::error_code error;
  std::filesystem::rename(path_, path_ + ".other-mission", error);
  if (error) {
    log()->warn(
        "{}: {} is another mission's journal and cannot be set aside ({}): starting it "
        "anew",
        kind_, path_, error.message());
  } else {
    log()->warn("{}: {} is another mission's journal: set aside as {}.other-mission", kind_, path_,
                path_);
  }
}

void StepJournal::append(int step, const std::string& payload) {
  out_ << step << ' ' << payload << '\n' << std::flush;
  if (!out_) {
    if (failed_writes_++ == 0) {
      log()->error(
          "{}: writing its journal {} failed at step {}: this and later steps would not "
          "survive a restart",
          kind_, path_, step);
    }
    out_.clear();
  }
}

}  // namespace igmpc::runtime
