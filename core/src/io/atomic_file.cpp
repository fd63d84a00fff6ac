#include "ukms/io/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>

namespace ukms {
namespace {

std::atomic<AtomicWriteFault> g_fault{AtomicWriteFault::none};

std::string errno_text() { return std::strerror(errno); }

// Where the bytes go. A cell saved through a symbolic link updates the file the
// link names and keeps the link (renaming over the link would replace it with a
// copy and leave the linked file stale).
std::filesystem::path through_links(std::filesystem::path path) {
  std::error_code ec;
  for (int hop = 0; hop < 40 && std::filesystem::is_symlink(path, ec); ++hop) {
    const std::filesystem::path next = std::filesystem::read_symlink(path, ec);
    if (ec) break;
    path = next.is_absolute() ? next : path.parent_path() / next;
  }
  return path;
}

// A new file in `dir` that no other writer uses.
int open_temporary(const std::filesystem::path& dir, const std::string& stem, std::filesystem::path& tmp) {
  std::random_device rd;
  for (int attempt = 0; attempt < 100; ++attempt) {
    tmp = dir / ("." + stem + ".tmp" + std::to_string(rd() % 1000000));
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0 || errno != EEXIST) return fd;
  }
  return -1;
}

// Makes the rename itself durable; a file system that cannot sync a folder is not
// an error (the data is already on disk).
void sync_folder(const std::filesystem::path& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

void inject_atomic_write_fault(AtomicWriteFault fault) { g_fault = fault; }

Status write_file_atomically(const std::filesystem::path& path, std::string_view content) {
  const AtomicWriteFault fault = g_fault.exchange(AtomicWriteFault::none);
  const std::filesystem::path target = through_links(path);
  const std::filesystem::path dir = target.has_parent_path() ? target.parent_path() : ".";
  std::filesystem::path tmp;
  const int fd = open_temporary(dir, target.filename().string(), tmp);
  if (fd < 0) return Error{"cannot write '" + path.string() + "': " + errno_text()};
  auto fail = [&](const std::string& why) {
    ::close(fd);
    ::unlink(tmp.c_str());
    return Status(Error{"cannot write '" + path.string() + "': " + why});
  };
  std::size_t done = 0;
  while (done < content.size()) {
    if (fault == AtomicWriteFault::write) {
      errno = ENOSPC;
      return fail(errno_text() + " (injected)");
    }
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      return fail(errno_text());
    }
    done += static_cast<std::size_t>(n);
  }
  struct stat existing {};
  // A replaced file keeps its permissions (a private or group-writable cell stays so).
  if (::stat(target.c_str(), &existing) == 0 && ::fchmod(fd, existing.st_mode & 07777) != 0)
    return fail(errno_text());
  if (fault == AtomicWriteFault::write) {  // empty content: the write stage still fails
    errno = ENOSPC;
    return fail(errno_text() + " (injected)");
  }
  if (::fsync(fd) != 0) return fail(errno_text());
  if (::close(fd) != 0) {
    ::unlink(tmp.c_str());
    return Error{"cannot write '" + path.string() + "': " + errno_text()};
  }
  if (fault == AtomicWriteFault::rename || ::rename(tmp.c_str(), target.c_str()) != 0) {
    const std::string why = fault == AtomicWriteFault::rename ? "rename failed (injected)" : errno_text();
    ::unlink(tmp.c_str());
    return Error{"cannot replace '" + path.string() + "': " + why};
  }
  sync_folder(dir);
  return Status::ok();
}

Expected<std::string> read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{"cannot open '" + path.string() + "': " + errno_text()};
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad()) return Error{"cannot read '" + path.string() + "'"};
  return s.str();
}

}  // namespace ukms
