#include "vsa/core/output_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>

namespace vsa {

namespace {

constexpr std::size_t kBuffer = 1 << 16;

bool starts_with(const std::string& s, const char* prefix) {
  return s.rfind(prefix, 0) == 0;
}

// A name that no other writer (thread or process) picks: pid and a process-wide counter.
std::filesystem::path temporary_for(const std::filesystem::path& target) {
  static std::atomic<unsigned> counter{0};
  std::filesystem::path dir = target.parent_path();
  if (dir.empty()) dir = ".";
  std::string name = ".";
  name += target.filename().string();
  name += ".tmp-";
  name += std::to_string(::getpid());
  name += '-';
  name += std::to_string(counter.fetch_add(1));
  return dir / name;
}

}  // namespace

OutputFile::OutputFile(std::filesystem::path path) : path_(std::move(path)) {
  buf_.reserve(kBuffer);
  const std::string p = path_.string();
  if (p.empty()) throw IoError("cannot write an output with an empty path");
  if (p == "-") {
    fd_ = STDOUT_FILENO;
    own_fd_ = false;
    direct_ = true;
    return;
  }
  struct stat st {};
  const bool exists = ::stat(p.c_str(), &st) == 0;
  if ((exists && !S_ISREG(st.st_mode)) || starts_with(p, "/dev/") || starts_with(p, "/proc/")) {
    direct_ = true;
    fd_ = ::open(p.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
    if (fd_ < 0) fail(errno);
    return;
  }
  std::error_code ec;
  target_ = exists ? std::filesystem::canonical(path_, ec) : path_;
  if (ec) target_ = path_;
  for (int attempt = 0; fd_ < 0; ++attempt) {
    tmp_ = temporary_for(target_);
    // O_EXCL: never another's file; mode 0666 less the umask, like any new file.
    fd_ = ::open(tmp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd_ < 0 && (errno != EEXIST || attempt > 100)) {
      const int err = errno;
      tmp_.clear();
      fail(err);
    }
  }
  if (exists) (void)::fchmod(fd_, st.st_mode & 07777);  // the file keeps its permissions
}

OutputFile::~OutputFile() {
  discard();
}

void OutputFile::fail(int err) {
  const std::string msg = "cannot write " + path_.string() + ": " + std::strerror(err);
  discard();
  throw IoError(msg);
}

void OutputFile::discard() noexcept {
  if (fd_ >= 0 && own_fd_) ::close(fd_);
  fd_ = -1;
  buf_.clear();
  if (!tmp_.empty()) {
    ::unlink(tmp_.c_str());
    tmp_.clear();
  }
}

void OutputFile::drain() {
  std::size_t off = 0;
  while (off < buf_.size()) {
    const ssize_t r = ::write(fd_, buf_.data() + off, buf_.size() - off);
    if (r < 0 && errno == EINTR) continue;
    if (r < 0) fail(errno);
    if (r == 0) fail(ENOSPC);
    off += static_cast<std::size_t>(r);
  }
  buf_.clear();
}

void OutputFile::write(std::string_view text) {
  if (fd_ < 0) throw IoError("cannot write " + path_.string() + ": the file is closed");
  if (buf_.size() + text.size() > kBuffer) {
    drain();
    if (text.size() > kBuffer) {
      buf_.assign(text);
      drain();
      return;
    }
  }
  buf_.append(text);
}

void OutputFile::commit() {
  if (fd_ < 0) throw IoError("cannot write " + path_.string() + ": the file is closed");
  drain();
  if (!direct_ && ::fsync(fd_) != 0) fail(errno);
  if (own_fd_) {
    const int fd = fd_;
    fd_ = -1;
    if (::close(fd) != 0) fail(errno);
  } else {
    fd_ = -1;
  }
  if (direct_) return;
  if (::rename(tmp_.c_str(), target_.c_str()) != 0) fail(errno);
  tmp_.clear();
  // The rename itself reaches the disk with the directory (best effort: not every file system).
  std::filesystem::path dir = target_.parent_path();
  if (dir.empty()) dir = ".";
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    (void)::fsync(dfd);
    ::close(dfd);
  }
}

void write_file_atomically(const std::filesystem::path& path, std::string_view text) {
  OutputFile f(path);
  f.write(text);
  f.commit();
}

bool same_file(const std::filesystem::path& a, const std::filesystem::path& b) {
  struct stat sa {
  }, sb{};
  if (::stat(a.c_str(), &sa) != 0 || ::stat(b.c_str(), &sb) != 0) return false;
  return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
}

}  // namespace vsa
