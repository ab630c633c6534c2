#pragma once
// Transports carry protocol messages between host and rig. One interface (open, write,
// asynchronous read, close) for a serial port (COBS frames), SocketCAN (raw CAN socket) and SLCAN
// (Lawicel ASCII over a serial port); the bench loop cannot tell them apart. All run on a
// Boost.Asio io_context: the handlers of async_read run on the thread that runs it.
#include <boost/asio/io_context.hpp>
#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>

#include "vsa/hardware/protocol.hpp"

namespace vsa::hw {

// A port that cannot be opened, configured or written; what() names the device and the cause.
class TransportError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct LinkCounters {
  proto::DecodeCounters decode{};  // frames received: ok and every rejection by cause
  std::uint64_t bytes_rx = 0;
  std::uint64_t bytes_tx = 0;
  std::uint64_t messages_tx = 0;
  std::uint64_t tx_dropped = 0;      // could not be written (buffer full) or dropped on purpose
  std::uint64_t tx_corrupted = 0;    // corrupted on purpose (fault injection)
  std::uint64_t foreign = 0;         // CAN frames of other nodes, SLCAN lines that are not frames
  std::uint64_t adapter_errors = 0;  // SLCAN adapter answered BEL
};

// Fault injection for the virtual rig (and tests): applied to outgoing messages.
struct Impairments {
  double drop_probability = 0.0;     // message not sent
  double corrupt_probability = 0.0;  // one byte of the message flipped on the wire
  unsigned seed = 1;
};

class Transport {
 public:
  using MessageHandler = std::function<void(const proto::Message&)>;
  // Called once when reading stops because of an error (not after close()).
  using ErrorHandler = std::function<void(const std::string&)>;

  virtual ~Transport() = default;
  // Opens and configures the port and binds it to io. Throws TransportError.
  virtual void open(boost::asio::io_context& io) = 0;
  virtual void close() = 0;
  virtual bool is_open() const = 0;
  // Sends one message without blocking the caller for long (a full buffer drops the message and
  // counts it in tx_dropped). Throws TransportError when the port has failed.
  virtual void write(const proto::Message& m) = 0;
  // Starts reading; on_message runs for every valid message until close() or an error.
  virtual void async_read(MessageHandler on_message, ErrorHandler on_error) = 0;
  // Counters; call on the io_context's thread (or when it is not running).
  virtual LinkCounters counters() const = 0;
  virtual std::string describe() const = 0;
  virtual void set_impairments(const Impairments& imp) = 0;
};

// Serial framing (COBS + CRC-16) over a tty or a pseudo-terminal. baud 0 keeps the port's speed;
// any rate up to 3'000'000 is accepted (non-standard rates through termios2/BOTHER).
std::unique_ptr<Transport> make_serial_transport(const std::string& device, unsigned baud);
// The same framing over a descriptor the caller already opened (a pty master, a socket, a pipe);
// the transport takes ownership of fd.
std::unique_ptr<Transport> make_fd_transport(int fd, const std::string& name);

// SocketCAN raw socket on interface `iface` (e.g. "can0", "vcan0").
std::unique_ptr<Transport> make_socketcan_transport(
    const std::string& iface, std::uint16_t can_base = proto::kDefaultCanBase);
// The same protocol over a descriptor that carries struct can_frame datagrams (a SocketCAN socket
// or, in tests, one end of socketpair(AF_UNIX, SOCK_SEQPACKET)); takes ownership of fd.
std::unique_ptr<Transport> make_can_fd_transport(int fd, const std::string& name,
                                                 std::uint16_t can_base = proto::kDefaultCanBase);

enum class SlcanRole {
  kHost,     // we talk to a USB–CAN adapter: open sends "C", "S<n>", "O"; frames are 't' lines
  kAdapter,  // we are the adapter (virtual rig): answer the set-up commands, send 't' lines
};
// SLCAN (Lawicel) over a serial device; can_bitrate is the CAN bus rate (10k…1M).
std::unique_ptr<Transport> make_slcan_transport(const std::string& device, unsigned baud,
                                                unsigned can_bitrate = 1000000,
                                                std::uint16_t can_base = proto::kDefaultCanBase);
std::unique_ptr<Transport> make_slcan_fd_transport(int fd, const std::string& name, SlcanRole role,
                                                   unsigned can_bitrate = 1000000,
                                                   std::uint16_t can_base = proto::kDefaultCanBase);

// Opens a tty in raw mode (8N1, no flow control, VMIN/VTIME for low latency, ASYNC_LOW_LATENCY
// where the driver has it) at the given baud (0 = leave as is). Returns a non-blocking fd.
int open_serial_fd(const std::string& device, unsigned baud);
// Why open(2) of `device` failed with errno `err`, in words a user can act on: "cannot open
// <device>: <strerror>" and, for a permission, the group that owns the port (dialout) and how to
// join it; for a missing port, where the plugged-in adapters are listed.
std::string port_open_error(const std::string& device, int err);
// Puts an open tty descriptor into raw mode (used for both ends of a pseudo-terminal).
void make_raw(int fd);

// SLCAN text for one CAN frame ("tIIILDD…\r"), and the parser for one line without its '\r'.
// Raises the calling thread to SCHED_FIFO at `priority` (1…99); false if not permitted.
bool set_realtime_priority(int priority);

std::string slcan_format(const proto::CanFrame& f);
bool slcan_parse(const char* line, std::size_t n, proto::CanFrame& out);

}  // namespace vsa::hw
