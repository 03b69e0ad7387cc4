// SPDX-License-Identifier: Apache-2.0
#include "igmpc/scenario/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace igmpc {
namespace {

/// What a file that is not a regular file is, for the message.
std::string kindOf(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a file";
}

/// Closes the descriptor when it goes out of scope.
class Descriptor {
 public:
  explicit Descriptor(int descriptor) : descriptor_(descriptor) {}
  ~Descriptor() {
    if (descriptor_ >= 0) ::close(descriptor_);
  }
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  int get() const { return descriptor_; }

 private:
  int descriptor_;
};

}  // namespace

std::string readInputFile(const std::string& path, std::size_t max_bytes, const std::string& what) {
  // O_NONBLOCK: opening a FIFO with no writer would otherwise wait for one for ever. It changes
  // nothing for a regular file.
  const Descriptor file(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC));
  if (file.get() < 0) throw InputFileError(path + ": cannot open: " + std::strerror(errno));
  struct stat status {};
  if (::fstat(file.get(), &status) != 0) {
    throw InputFileError(path + ": cannot read: " + std::strerror(errno));
  }
  if (!S_ISREG(status.st_mode)) {
    throw InputFileError(path + ": not a regular file (" + kindOf(status.st_mode) + "); " + what +
                         " is read from a regular file only");
  }
  auto too_large = [&](std::size_t size) {
    return InputFileError(path + ": larger than the " + std::to_string(max_bytes) + " bytes " +
                          what + " may have (" + std::to_string(size) + " bytes)");
  };
  if (static_cast<std::size_t>(status.st_size) > max_bytes) {
    throw too_large(static_cast<std::size_t>(status.st_size));
  }
  // Read until the end, but never past the cap: the file may grow while it is read.
  std::string text;
  text.resize(static_cast<std::size_t>(status.st_size));
  std::size_t used = 0;
  while (true) {
    if (used == text.size()) {
      if (text.size() > max_bytes) throw too_large(text.size());
      text.resize(std::min(max_bytes + 1, std::max<std::size_t>(text.size() * 2, 4096)));
    }
    const ssize_t count = ::read(file.get(), text.data() + used, text.size() - used);
    if (count < 0 && errno == EINTR) continue;
    if (count < 0) throw InputFileError(path + ": cannot read: " + std::strerror(errno));
    if (count == 0) break;
    used += static_cast<std::size_t>(count);
  }
  if (used > max_bytes) throw too_large(used);
  text.resize(used);
  return text;
}

}  // namespace igmpc
