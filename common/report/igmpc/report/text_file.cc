// SPDX-License-Identifier: Apache-2.0
#include "igmpc/report/text_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace igmpc {
namespace {

// "PATH: cannot WHAT: REASON", naming the file the caller asked for (not the temporary).
[[noreturn]] void fail(const std::string& path, const std::string& what, int error_number) {
  throw std::runtime_error(path + ": cannot " + what + ": " + std::strerror(error_number));
}

}  // namespace

void writeTextFile(const std::string& path, std::string_view text) {
  namespace fs = std::filesystem;
  if (path.empty()) throw std::runtime_error("writeTextFile: the path is empty");
  const fs::path target(path);
  if (target.has_parent_path()) {
    std::error_code error;
    fs::create_directories(target.parent_path(), error);
    if (error) {
      throw std::runtime_error(path + ": cannot create its folder: " + error.message());
    }
  }
  static std::atomic<unsigned> counter{0};
  const std::string temporary =
      path + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter.fetch_add(1));
  const int descriptor = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (descriptor < 0) fail(path, "write", errno);
  std::size_t written = 0;
  while (written < text.size()) {
    const ssize_t count = ::write(descriptor, text.data() + written, text.size() - written);
    if (count < 0 && errno == EINTR) continue;
    if (count < 0) {
      const int error_number = errno;
      ::close(descriptor);
      ::unlink(temporary.c_str());
      fail(path, "write", error_number);
    }
    written += static_cast<std::size_t>(count);
  }
  // fsync before rename: after a crash the path holds the old or the new text, never a stub.
  const int synced = ::fsync(descriptor);
  const int sync_error = errno;
  const int closed = ::close(descriptor);
  if (synced != 0 || closed != 0) {
    const int error_number = synced != 0 ? sync_error : errno;
    ::unlink(temporary.c_str());
    fail(path, "write", error_number);
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    const int error_number = errno;
    ::unlink(temporary.c_str());
    fail(path, "rename the temporary file into place", error_number);
  }
}

}  // namespace igmpc
