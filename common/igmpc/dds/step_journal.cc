#include "igmpc/dds/step_journal.h"

#include <cstdio>
#include <sstream>

#include "igmpc/logging.h"

namespace igmpc::dds {
namespace {

std::string header(const std::string& kind, std::uint64_t mission_tag) {
  char tag[17];
  std::snprintf(tag, sizeof tag, "%016llx", static_cast<unsigned long long>(mission_tag));
  return "igmpc " + kind + " journal 1, mission " + tag;
}

}  // namespace

StepJournal::StepJournal(std::string path, std::string kind, std::uint64_t mission_tag, bool resume)
    : path_(std::move(path)), kind_(std::move(kind)) {
  const std::string expected = header(kind_, mission_tag);
  bool keep = false;
  if (resume) {
    std::ifstream in(path_, std::ios::binary);
    std::ostringstream whole;
    whole << in.rdbuf();
    const std::string text = whole.str();
    std::size_t begin = text.find('\n');
    if (begin != std::string::npos && text.substr(0, begin) == expected) {
      keep = true;
      int number = 1;
      for (++begin; begin < text.size();) {
        ++number;
        const std::size_t end_of_line = text.find('\n', begin);
        if (end_of_line == std::string::npos) {
          // Cut by a kill mid-write: that step is taken up again from elsewhere.
          log()->warn("{}: {}:{}: the last journal line is cut; ignored", kind_, path_, number);
          break;
        }
        std::istringstream line(text.substr(begin, end_of_line - begin));
        int step = -1;
        std::string payload;
        if (line >> step && step >= 0 && std::getline(line >> std::ws, payload) &&
            !payload.empty()) {
          steps_[step] = payload;
        } else {
          log()->warn("{}: {}:{}: unreadable journal line ignored", kind_, path_, number);
        }
        begin = end_of_line + 1;
      }
      log()->info("{}: {} steps read back from its journal {}", kind_, steps_.size(), path_);
    } else if (!text.empty()) {
      log()->warn("{}: {} is another mission's journal: starting it anew", kind_, path_);
    }
  }
  out_.open(path_, keep ? std::ios::app : std::ios::trunc);
  if (!keep) out_ << expected << '\n' << std::flush;
  if (!out_) {
    ++failed_writes_;
    log()->error("{}: cannot write its journal {}: its record would not survive a restart", kind_,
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

}  // namespace igmpc::dds
