#include "util/output.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <optional>

#include "util/input.hpp"

namespace diskcert {

namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(const std::string& what, const std::string& path, int err) {
  throw io_error("cannot " + what + " " + path + ": " + std::strerror(err));
}

// The file a chain of symbolic links starting at path finally names (path itself if it is no link);
// its status, or nullopt if nothing is there.  io_error on a loop or an unreadable link.
std::pair<fs::path, std::optional<struct stat>> resolve(const std::string& path) {
  fs::path p = path;
  for (int hops = 0; hops < 40; ++hops) {
    struct stat st {};
    if (::lstat(p.c_str(), &st) != 0) {
      if (errno == ENOENT) return {p, std::nullopt};
      fail("write", path, errno);
    }
    if (!S_ISLNK(st.st_mode)) return {p, st};
    std::error_code ec;
    const fs::path target = fs::read_symlink(p, ec);
    if (ec) fail("write", path, ec.value());
    p = target.is_absolute() ? target : p.parent_path() / target;
  }
  fail("write", path, ELOOP);
}

// Writes all of text to fd; false (errno set) on the first failed write.
bool write_all(int fd, const std::string& text) {
  size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<size_t>(n);
  }
  return true;
}

// A device, FIFO or socket: open it for writing (no creation, no rename), write, close.
void write_in_place(const fs::path& target, const std::string& path, const std::string& text) {
  const int fd = ::open(target.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC);
  if (fd < 0) fail("write", path, errno);
  if (!write_all(fd, text)) {
    const int err = errno;
    ::close(fd);
    fail("write", path, err);
  }
  if (::close(fd) != 0) fail("write", path, errno);
}

// A fresh file beside target (O_EXCL: never an existing one), and its name.
std::pair<int, std::string> create_beside(const fs::path& target, const std::string& path) {
  static std::atomic<unsigned long> counter{0};
  for (int attempt = 0; attempt < 100; ++attempt) {
    const std::string tmp = target.string() + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0) return {fd, tmp};
    if (errno != EEXIST) fail("write", path, errno);
  }
  fail("write", path, EEXIST);
}

// Nothing or a regular file at target: write a file beside it, then rename it over target.
void write_and_rename(const fs::path& target, const std::optional<struct stat>& old, const std::string& path, const std::string& text) {
  const auto [fd, tmp] = create_beside(target, path);
  int err = 0;
  if (old && ::fchmod(fd, old->st_mode & 07777) != 0) err = errno;
  if (err == 0 && !write_all(fd, text)) err = errno;
  if (::close(fd) != 0 && err == 0) err = errno;
  if (err == 0 && ::rename(tmp.c_str(), target.c_str()) != 0) err = errno;
  if (err != 0) {
    ::unlink(tmp.c_str());
    fail("write", path, err);
  }
}

}  // namespace

void write_output_file(const std::string& path, const std::string& text) {
  const auto [target, st] = resolve(path);
  if (st && S_ISDIR(st->st_mode)) throw io_error("cannot write " + path + ": it is a directory");
  if (st && !S_ISREG(st->st_mode)) return write_in_place(target, path, text);
  write_and_rename(target, st, path, text);
}

void prepare_output_dir(const std::string& dir) {
  struct stat st {};
  if (::stat(dir.c_str(), &st) == 0 && !S_ISDIR(st.st_mode))
    throw io_error("cannot write into " + dir + ": it exists and is not a directory");
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw io_error("cannot create " + dir + ": " + ec.message());
  const auto [fd, tmp] = create_beside(fs::path(dir) / ".diskcert-probe", dir);
  ::close(fd);
  ::unlink(tmp.c_str());
}

}  // namespace diskcert
