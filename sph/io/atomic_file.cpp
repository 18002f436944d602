#include "sph/io/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

namespace floatsph {
namespace {

// Distinguishes temporary files of concurrent writers within one process.
std::atomic<unsigned long> temp_counter{0};

[[noreturn]] void fail(const std::filesystem::path& path, const char* what, int error) {
  throw std::runtime_error("cannot write file '" + path.string() + "': " + what + ": " +
                           std::strerror(error));
}

bool write_all(int fd, std::string_view content) {
  const char* p = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  return true;
}

// Makes the rename itself durable. Some file systems refuse fsync on a
// directory; the data are already safe then, so errors are ignored.
void sync_directory(const std::filesystem::path& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

void write_file_atomically(const std::filesystem::path& path, std::string_view content) {
  if (path.filename().empty()) fail(path, "no file name", EINVAL);
  std::filesystem::path dir = path.parent_path();
  if (dir.empty()) dir = ".";
  std::string temp_name = ".";
  temp_name += path.filename().string();
  temp_name += ".tmp.";
  temp_name += std::to_string(::getpid());
  temp_name += '.';
  temp_name += std::to_string(temp_counter.fetch_add(1));
  const std::filesystem::path temp = dir / temp_name;

  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail(path, "cannot create temporary file", errno);

  auto abandon = [&](const char* what) {
    const int error = errno;
    ::close(fd);
    ::unlink(temp.c_str());
    fail(path, what, error);
  };
  if (!write_all(fd, content)) abandon("write failed");
  if (::fsync(fd) != 0) abandon("fsync failed");
  if (::close(fd) != 0) {
    const int error = errno;
    ::unlink(temp.c_str());
    fail(path, "close failed", error);
  }
  if (::rename(temp.c_str(), path.c_str()) != 0) {
    const int error = errno;
    ::unlink(temp.c_str());
    fail(path, "rename failed", error);
  }
  sync_directory(dir);
}

}  // namespace floatsph
