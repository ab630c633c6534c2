#pragma once
// Output files that are either complete or absent. Every write is checked; a regular file is
// written to a temporary in the destination's directory, flushed to disk and renamed over the
// destination by commit(), so an error, a divergence or a crash leaves the destination as it was.
// A special file (a device such as /dev/full or a terminal, a FIFO, anything under /dev or /proc,
// or "-" for standard output) cannot be replaced by a rename: it is written directly, still with
// every write and the close checked.
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

namespace vsa {

// An output that could not be written; what() names the path and the reason (strerror).
class IoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class OutputFile {
 public:
  // Opens the temporary (or the special file). Throws IoError.
  explicit OutputFile(std::filesystem::path path);
  ~OutputFile();  // without commit(): the temporary is removed, the destination untouched
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  void write(std::string_view text);  // buffered; throws IoError
  // Writes what is buffered, fsyncs, closes and renames onto the destination. Throws IoError
  // (and removes the temporary). Once only.
  void commit();
  void discard() noexcept;  // removes the temporary; a direct write stays as far as it got

  const std::filesystem::path& path() const { return path_; }
  bool direct() const { return direct_; }  // written in place (special file, standard output)

 private:
  void drain();
  [[noreturn]] void fail(int err);

  std::filesystem::path path_;    // as given
  std::filesystem::path target_;  // what the rename replaces (symlinks resolved)
  std::filesystem::path tmp_;     // empty when direct
  int fd_ = -1;
  bool own_fd_ = true;
  bool direct_ = false;
  std::string buf_;
};

// The whole of `text` to `path` through an OutputFile. Throws IoError.
void write_file_atomically(const std::filesystem::path& path, std::string_view text);

// True when both exist and are the same file (device and inode), whatever the spelling.
bool same_file(const std::filesystem::path& a, const std::filesystem::path& b);

}  // namespace vsa
