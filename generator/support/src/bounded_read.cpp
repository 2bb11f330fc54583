// @file bounded_read.cpp: reads at most max_bytes + 1 bytes of a regular file.
#include "impactgen/support/bounded_read.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>

namespace impactgen {

ReadStatus read_bounded(const std::string& path, std::size_t max_bytes, std::string& text) {
  // O_NONBLOCK: opening a FIFO without a writer would otherwise wait for one forever
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return ReadStatus::cannot_open;
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    return ReadStatus::not_regular;
  }
  text.clear();
  char buffer[1 << 16];
  ReadStatus status = ReadStatus::ok;
  while (text.size() <= max_bytes) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) status = ReadStatus::cannot_open;
    if (n <= 0) break;
    text.append(buffer, static_cast<std::size_t>(n));
  }
  ::close(fd);
  if (status == ReadStatus::ok && text.size() > max_bytes) status = ReadStatus::too_large;
  return status;
}

std::string not_regular_message(const std::string& what) {
  return what +
         " is not a regular file (a FIFO, a device or a directory is refused unread: it could "
         "block or never end); give a file";
}

}  // namespace impactgen
