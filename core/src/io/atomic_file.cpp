#include "ukms/io/atomic_file.hpp"

#include <fcntl.h>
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

}  // namespace

void inject_atomic_write_fault(AtomicWriteFault fault) { g_fault = fault; }

Status write_file_atomically(const std::filesystem::path& path, std::string_view content) {
  const AtomicWriteFault fault = g_fault.exchange(AtomicWriteFault::none);
  const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : ".";
  std::random_device rd;
  const std::filesystem::path tmp =
      dir / ("." + path.filename().string() + ".tmp" + std::to_string(rd() % 1000000));
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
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
  if (fault == AtomicWriteFault::write) {  // empty content: the write stage still fails
    errno = ENOSPC;
    return fail(errno_text() + " (injected)");
  }
  if (::fsync(fd) != 0) return fail(errno_text());
  if (::close(fd) != 0) {
    ::unlink(tmp.c_str());
    return Error{"cannot write '" + path.string() + "': " + errno_text()};
  }
  if (fault == AtomicWriteFault::rename || ::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = fault == AtomicWriteFault::rename ? "rename failed (injected)" : errno_text();
    ::unlink(tmp.c_str());
    return Error{"cannot replace '" + path.string() + "': " + why};
  }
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
