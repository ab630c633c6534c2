// libFuzzer target for SLCAN (Lawicel) input: the line parser slcan_parse on every '\r'-separated
// line, and the SLCAN transport's own line splitting, driven over a socketpair as host or as
// adapter (the first byte picks the role and the chunk size).
// Built and run by scripts/fuzz.sh (clang, -fsanitize=fuzzer,address,undefined).
#include <sys/socket.h>
#include <unistd.h>

#include <boost/asio/io_context.hpp>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

#include "vsa/hardware/protocol.hpp"
#include "vsa/hardware/transport.hpp"

namespace hw = vsa::hw;
namespace proto = vsa::proto;

namespace {

int hex(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

// One line without its '\r': what slcan_parse accepts is a well-formed standard frame, and
// formats back to the same line (up to the case of the hex digits).
void check_line(const char* line, std::size_t n) {
  proto::CanFrame f;
  if (!hw::slcan_parse(line, n, f)) return;
  if (f.id > 0x7FF || f.dlc > 8) __builtin_trap();
  const std::string s = hw::slcan_format(f);
  if (s.size() != n + 1 || s.back() != '\r' || s[0] != line[0]) __builtin_trap();
  for (std::size_t i = 1; i < n; ++i) {
    if (hex(s[i]) != hex(line[i])) __builtin_trap();
  }
  proto::CanFrame again;
  if (!hw::slcan_parse(s.data(), s.size() - 1, again)) __builtin_trap();
  if (again.id != f.id || again.dlc != f.dlc || std::memcmp(again.data, f.data, f.dlc) != 0) {
    __builtin_trap();
  }
}

void drain(int fd) {
  char buf[4096];
  while (::recv(fd, buf, sizeof buf, MSG_DONTWAIT) > 0) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const char* text = reinterpret_cast<const char*>(data);
  // The parser alone, on every line.
  std::size_t start = 0;
  for (std::size_t i = 0; i <= size; ++i) {
    if (i == size || text[i] == '\r') {
      check_line(text + start, i - start);
      start = i + 1;
    }
  }
  if (size == 0) return 0;

  // The transport's stream logic: bytes in chunks of 1..32, as host or adapter.
  const hw::SlcanRole role = (data[0] & 1) ? hw::SlcanRole::kAdapter : hw::SlcanRole::kHost;
  const std::size_t chunk = 1 + (data[0] >> 1) % 32;
  int sv[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM, 0, sv) != 0) return 0;
  {
    boost::asio::io_context io;
    auto t = hw::make_slcan_fd_transport(sv[0], "fuzz", role);
    t->open(io);
    std::size_t messages = 0;
    t->async_read([&](const proto::Message&) { ++messages; }, [](const std::string&) {});
    for (std::size_t off = 1; off < size; off += chunk) {
      const std::size_t n = size - off < chunk ? size - off : chunk;
      if (::send(sv[1], data + off, n, MSG_NOSIGNAL) != static_cast<ssize_t>(n)) break;
      io.poll();
      drain(sv[1]);  // the adapter's answers
    }
    io.poll();
    const hw::LinkCounters c = t->counters();
    if (c.bytes_rx > size) __builtin_trap();
    (void)messages;
    t->close();
    io.poll();
  }
  ::close(sv[1]);
  return 0;
}
