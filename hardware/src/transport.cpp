// Serial (COBS), SocketCAN and SLCAN transports on Boost.Asio descriptors.
#include "vsa/hardware/transport.hpp"

#include <fcntl.h>
#include <grp.h>
#include <linux/can.h>
#include <linux/can/raw.h>
#include <linux/serial.h>
#include <net/if.h>
#include <poll.h>
#include <pthread.h>
#include <sched.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <boost/asio/buffer.hpp>
#include <boost/asio/posix/stream_descriptor.hpp>
#include <cerrno>
#include <cstring>
#include <optional>
#include <random>
#include <vector>

#include "vsa/hardware/crc.hpp"
#include "vsa/hardware/port_lock.hpp"

namespace vsa::hw {

namespace detail {
bool set_baud_termios2(int fd, unsigned baud);
}

namespace {

std::string errno_text(int e) {
  return std::strerror(e);
}

speed_t standard_speed(unsigned baud) {
  switch (baud) {
    case 9600:
      return B9600;
    case 19200:
      return B19200;
    case 38400:
      return B38400;
    case 57600:
      return B57600;
    case 115200:
      return B115200;
    case 230400:
      return B230400;
    case 460800:
      return B460800;
    case 500000:
      return B500000;
    case 576000:
      return B576000;
    case 921600:
      return B921600;
    case 1000000:
      return B1000000;
    case 1152000:
      return B1152000;
    case 1500000:
      return B1500000;
    case 2000000:
      return B2000000;
    case 2500000:
      return B2500000;
    case 3000000:
      return B3000000;
    default:
      return 0;
  }
}

// Shared plumbing: a non-blocking descriptor on an io_context, a read loop, a bounded writer and
// the fault injection. Subclasses turn bytes into messages and back.
class FdTransport : public Transport {
 public:
  FdTransport(int fd, std::string name) : pending_fd_(fd), name_(std::move(name)) {}
  ~FdTransport() override { FdTransport::close(); }

  void open(boost::asio::io_context& io) override {
    if (sd_ && sd_->is_open()) return;
    const int fd = acquire_fd();
    const int flags = ::fcntl(fd, F_GETFL);
    if (flags < 0 || ::fcntl(fd, F_SETFL, flags | O_NONBLOCK) != 0) {
      const int e = errno;
      ::close(fd);
      throw TransportError(name_ + ": fcntl: " + errno_text(e));
    }
    struct stat st {};
    socket_ = ::fstat(fd, &st) == 0 && S_ISSOCK(st.st_mode);
    sd_.emplace(io, fd);
    on_open();
  }
  void close() override {
    if (sd_ && sd_->is_open()) {
      boost::system::error_code ec;
      closing_ = true;
      sd_->cancel(ec);
      sd_->close(ec);
    }
    if (pending_fd_ >= 0) {
      ::close(pending_fd_);
      pending_fd_ = -1;
    }
  }
  bool is_open() const override { return sd_ && sd_->is_open() && !failed_; }
  void async_read(MessageHandler on_message, ErrorHandler on_error) override {
    if (!sd_ || !sd_->is_open()) throw TransportError(name_ + ": not open");
    on_message_ = std::move(on_message);
    on_error_ = std::move(on_error);
    closing_ = false;
    start_read();
  }
  LinkCounters counters() const override {
    LinkCounters c = counters_;
    c.decode = decode_counters();
    return c;
  }
  std::string describe() const override { return name_; }
  void set_impairments(const Impairments& imp) override {
    imp_ = imp;
    rng_.seed(imp.seed);
  }
  void write(const proto::Message& m) override {
    if (!sd_ || !sd_->is_open() || failed_) throw TransportError(name_ + ": port is not open");
    if (imp_.drop_probability > 0 && uniform_() < imp_.drop_probability) {
      ++counters_.tx_dropped;
      return;
    }
    const bool corrupt = imp_.corrupt_probability > 0 && uniform_() < imp_.corrupt_probability;
    if (corrupt) ++counters_.tx_corrupted;
    if (send(m, corrupt)) ++counters_.messages_tx;
  }

 protected:
  virtual int acquire_fd() {
    const int fd = pending_fd_;
    pending_fd_ = -1;
    if (fd < 0) throw TransportError(name_ + ": no descriptor");
    return fd;
  }
  virtual void on_open() {}
  virtual void on_bytes(const std::uint8_t* data, std::size_t n) = 0;
  virtual proto::DecodeCounters decode_counters() const = 0;
  // Encodes and writes m; `corrupt` asks for one damaged byte/segment. False if dropped.
  virtual bool send(const proto::Message& m, bool corrupt) = 0;

  void deliver(const proto::Message& m) {
    if (on_message_) on_message_(m);
  }
  std::size_t random_index(std::size_t n) {
    return static_cast<std::size_t>(uniform_() * static_cast<double>(n)) % n;
  }

  // Writes all of p[0, n) or nothing: a full buffer at the start drops the message; a partial
  // write is completed within a few milliseconds (a torn frame would cost the next frame too).
  bool write_bytes(const std::uint8_t* p, std::size_t n) {
    std::size_t off = 0;
    int waits = 0;
    while (off < n) {
      // To a socket whose peer has gone (the in-process virtual rig's, a test's), MSG_NOSIGNAL
      // makes the write fail with EPIPE instead of raising SIGPIPE, which would end the process.
      const ssize_t r = socket_ ? ::send(sd_->native_handle(), p + off, n - off, MSG_NOSIGNAL)
                                : ::write(sd_->native_handle(), p + off, n - off);
      if (r > 0) {
        off += static_cast<std::size_t>(r);
        continue;
      }
      if (r < 0 && errno == EINTR) continue;
      if (r < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == ENOBUFS)) {
        if (off == 0 || ++waits > 20) {
          ++counters_.tx_dropped;
          return false;
        }
        pollfd pfd{sd_->native_handle(), POLLOUT, 0};
        ::poll(&pfd, 1, 1);
        continue;
      }
      const int e = r < 0 ? errno : EIO;
      failed_ = true;
      // A port that is gone fails a write as it fails a read: say the same, whichever is first.
      const bool gone = e == EIO || e == ENXIO || e == ENODEV || e == EPIPE;
      throw TransportError(name_ + ": write failed (" + errno_text(e) + ")" +
                           (gone ? " — the port has closed or disappeared" : ""));
    }
    counters_.bytes_tx += n;
    return true;
  }

  LinkCounters counters_{};
  int pending_fd_ = -1;
  std::string name_;

 private:
  void start_read() {
    sd_->async_read_some(boost::asio::buffer(rx_), [this](const boost::system::error_code& ec,
                                                          std::size_t n) {
      if (ec) {
        if (closing_ || ec == boost::asio::error::operation_aborted) return;
        failed_ = true;
        std::string why = ec == boost::asio::error::eof ? std::string("end of file") : ec.message();
        if (on_error_) {
          on_error_(name_ + ": read failed (" + why + ") — the port has closed or disappeared");
        }
        return;
      }
      counters_.bytes_rx += n;
      on_bytes(rx_.data(), n);
      if (sd_ && sd_->is_open() && !closing_) start_read();
    });
  }
  double uniform_() { return std::uniform_real_distribution<double>(0.0, 1.0)(rng_); }

  std::optional<boost::asio::posix::stream_descriptor> sd_;
  std::array<std::uint8_t, 4096> rx_{};
  MessageHandler on_message_;
  ErrorHandler on_error_;
  bool closing_ = false;
  bool failed_ = false;
  bool socket_ = false;  // the descriptor is a socket: written with send(MSG_NOSIGNAL)
  Impairments imp_{};
  std::mt19937 rng_{1};
};

// ---------------------------------------------------------------------------------------------
// Serial: COBS frames with CRC-16.

class SerialTransport : public FdTransport {
 public:
  SerialTransport(int fd, std::string name) : FdTransport(fd, std::move(name)) {}
  SerialTransport(std::string device, unsigned baud)
      : FdTransport(-1, device), device_(std::move(device)), baud_(baud) {}

 protected:
  int acquire_fd() override {
    if (!device_.empty()) return open_serial_fd(device_, baud_);
    return FdTransport::acquire_fd();
  }
  void on_bytes(const std::uint8_t* data, std::size_t n) override {
    decoder_.feed(data, n, [this](const proto::Message& m) { deliver(m); });
  }
  proto::DecodeCounters decode_counters() const override { return decoder_.counters(); }
  bool send(const proto::Message& m, bool corrupt) override {
    std::uint8_t buf[proto::kMaxWireFrame];
    const std::size_t n = proto::encode_frame<BoostCrc16>(m, buf, sizeof buf);
    if (corrupt && n > 1) {
      const std::size_t i = random_index(n - 1);  // never the delimiter
      buf[i] = static_cast<std::uint8_t>(buf[i] ^ (1u << random_index(8)));
    }
    return write_bytes(buf, n);
  }

 private:
  std::string device_;
  unsigned baud_ = 0;
  proto::StreamDecoder<BoostCrc16> decoder_;
};

// ---------------------------------------------------------------------------------------------
// CAN transports: the message ↔ frames mapping of protocol.hpp; subclasses move frames.

class CanTransportBase : public FdTransport {
 public:
  CanTransportBase(int fd, std::string name, std::uint16_t base)
      : FdTransport(fd, std::move(name)), base_(base), reasm_(base) {}

 protected:
  proto::DecodeCounters decode_counters() const override { return reasm_.counters(); }
  void on_frame(const proto::CanFrame& f) {
    const auto foreign_before = reasm_.foreign();
    reasm_.feed(f, [this](const proto::Message& m) { deliver(m); });
    counters_.foreign += reasm_.foreign() - foreign_before;
  }
  bool send(const proto::Message& m, bool corrupt) override {
    proto::CanFrame frames[proto::kMaxCanSegments];
    const std::size_t n = proto::can_encode(m, tag_++, frames, base_);
    // On a real bus a damaged frame fails the CAN CRC and never arrives: drop one segment.
    const std::size_t skip = corrupt ? random_index(n) : n;
    bool all = true;
    for (std::size_t i = 0; i < n; ++i) {
      if (i == skip) continue;
      all = send_frame(frames[i]) && all;
    }
    return all;
  }
  virtual bool send_frame(const proto::CanFrame& f) = 0;

  std::uint16_t base_;

 private:
  proto::CanReassembler reasm_;
  std::uint8_t tag_ = 0;
};

class SocketCanTransport : public CanTransportBase {
 public:
  SocketCanTransport(int fd, std::string name, std::uint16_t base)
      : CanTransportBase(fd, std::move(name), base) {}
  SocketCanTransport(std::string iface, std::uint16_t base)
      : CanTransportBase(-1, "can:" + iface, base), iface_(std::move(iface)) {}

 protected:
  int acquire_fd() override {
    if (iface_.empty()) return FdTransport::acquire_fd();
    const int s = ::socket(PF_CAN, SOCK_RAW | SOCK_CLOEXEC, CAN_RAW);
    if (s < 0) throw TransportError(name_ + ": socket(PF_CAN): " + errno_text(errno));
    ifreq ifr{};
    std::strncpy(ifr.ifr_name, iface_.c_str(), IFNAMSIZ - 1);
    if (::ioctl(s, SIOCGIFINDEX, &ifr) != 0) {
      const int e = errno;
      ::close(s);
      throw TransportError(name_ + ": no such CAN interface (" + errno_text(e) + ")");
    }
    sockaddr_can addr{};
    addr.can_family = AF_CAN;
    addr.can_ifindex = ifr.ifr_ifindex;
    if (::bind(s, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
      const int e = errno;
      ::close(s);
      throw TransportError(name_ + ": bind: " + errno_text(e));
    }
    // Only the protocol's id range reaches us: base + 8·type + segment for types 1…12 is
    // base + 0x08…0x67, inside the 128 ids base…base + 0x7F (base a multiple of 0x80).
    can_filter filter{};
    filter.can_id = base_;
    filter.can_mask = 0x780;
    ::setsockopt(s, SOL_CAN_RAW, CAN_RAW_FILTER, &filter, sizeof filter);
    return s;
  }
  void on_bytes(const std::uint8_t* data, std::size_t n) override {
    // A raw CAN socket (and a SEQPACKET stand-in) delivers whole struct can_frame records.
    for (std::size_t off = 0; off + sizeof(can_frame) <= n; off += sizeof(can_frame)) {
      can_frame cf;
      std::memcpy(&cf, data + off, sizeof cf);
      if ((cf.can_id & (CAN_EFF_FLAG | CAN_RTR_FLAG | CAN_ERR_FLAG)) != 0 || cf.can_dlc > 8) {
        ++counters_.foreign;
        continue;
      }
      proto::CanFrame f;
      f.id = static_cast<std::uint16_t>(cf.can_id & CAN_SFF_MASK);
      f.dlc = cf.can_dlc;
      std::memcpy(f.data, cf.data, 8);
      on_frame(f);
    }
    if (n % sizeof(can_frame) != 0) ++counters_.foreign;
  }
  bool send_frame(const proto::CanFrame& f) override {
    can_frame cf{};
    cf.can_id = f.id;
    cf.can_dlc = f.dlc;
    std::memcpy(cf.data, f.data, 8);
    return write_bytes(reinterpret_cast<const std::uint8_t*>(&cf), sizeof cf);
  }

 private:
  std::string iface_;
};

// ---------------------------------------------------------------------------------------------
// SLCAN (Lawicel): "tIIIL<data hex>\r" per standard frame; set-up commands answered by "\r"
// (ok) or "\a" (error); some adapters acknowledge a transmit with "z\r".

char slcan_speed_code(unsigned bitrate) {
  switch (bitrate) {
    case 10000:
      return '0';
    case 20000:
      return '1';
    case 50000:
      return '2';
    case 100000:
      return '3';
    case 125000:
      return '4';
    case 250000:
      return '5';
    case 500000:
      return '6';
    case 800000:
      return '7';
    case 1000000:
      return '8';
    default:
      return 0;
  }
}

class SlcanTransport : public CanTransportBase {
 public:
  SlcanTransport(int fd, std::string name, SlcanRole role, unsigned bitrate, std::uint16_t base)
      : CanTransportBase(fd, std::move(name), base), role_(role), bitrate_(bitrate) {}
  SlcanTransport(std::string device, unsigned baud, unsigned bitrate, std::uint16_t base)
      : CanTransportBase(-1, "slcan:" + device, base),
        device_(std::move(device)),
        baud_(baud),
        role_(SlcanRole::kHost),
        bitrate_(bitrate) {}

 protected:
  int acquire_fd() override {
    if (slcan_speed_code(bitrate_) == 0) {
      throw TransportError(name_ + ": SLCAN has no code for a CAN bit rate of " +
                           std::to_string(bitrate_));
    }
    if (!device_.empty()) return open_serial_fd(device_, baud_);
    return FdTransport::acquire_fd();
  }
  void on_open() override {
    if (role_ != SlcanRole::kHost) return;
    // Close (ignore the answer), set the bit rate, open. Answers are consumed by the reader.
    const std::string setup = std::string("\rC\rS") + slcan_speed_code(bitrate_) + "\rO\r";
    write_bytes(reinterpret_cast<const std::uint8_t*>(setup.data()), setup.size());
  }
  void on_bytes(const std::uint8_t* data, std::size_t n) override {
    for (std::size_t i = 0; i < n; ++i) {
      const char c = static_cast<char>(data[i]);
      if (c == '\a') {
        ++counters_.adapter_errors;
        line_len_ = 0;
        overflow_ = false;
        continue;
      }
      if (c != '\r') {
        if (line_len_ < sizeof line_) {
          line_[line_len_++] = c;
        } else {
          overflow_ = true;
        }
        continue;
      }
      if (overflow_) {
        ++counters_.foreign;
      } else {
        on_line();
      }
      line_len_ = 0;
      overflow_ = false;
    }
  }
  bool send_frame(const proto::CanFrame& f) override {
    const std::string s = slcan_format(f);
    return write_bytes(reinterpret_cast<const std::uint8_t*>(s.data()), s.size());
  }

 private:
  void on_line() {
    if (line_len_ == 0) return;  // "\r" = ok
    const char c = line_[0];
    if (c == 't') {
      proto::CanFrame f;
      if (slcan_parse(line_, line_len_, f)) {
        on_frame(f);
      } else {
        ++counters_.foreign;
      }
      return;
    }
    if (role_ == SlcanRole::kAdapter) {
      // The commands a host sends to an adapter.
      std::string answer = "\r";
      switch (c) {
        case 'S':
        case 'O':
        case 'C':
        case 'F':
        case 'Z':
        case 'M':
        case 'm':
          break;
        case 'V':
          answer = "V1013\r";
          break;
        case 'v':
          answer = "vSTM32\r";
          break;
        case 'N':
          answer = "NVSA0\r";
          break;
        default:
          answer = "\a";
          ++counters_.foreign;
          break;
      }
      write_bytes(reinterpret_cast<const std::uint8_t*>(answer.data()), answer.size());
      return;
    }
    // Host: "z"/"Z" transmit acknowledgements, version strings and the like.
    if (c != 'z' && c != 'Z') ++counters_.foreign;
  }

  std::string device_;
  unsigned baud_ = 0;
  SlcanRole role_;
  unsigned bitrate_;
  char line_[32] = {};
  std::size_t line_len_ = 0;
  bool overflow_ = false;
};

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

}  // namespace

std::string slcan_format(const proto::CanFrame& f) {
  static constexpr char kHex[] = "0123456789ABCDEF";
  std::string s;
  s.reserve(22);
  s += 't';
  s += kHex[(f.id >> 8) & 0x7];
  s += kHex[(f.id >> 4) & 0xF];
  s += kHex[f.id & 0xF];
  s += kHex[f.dlc & 0xF];
  for (std::uint8_t i = 0; i < f.dlc && i < 8; ++i) {
    s += kHex[f.data[i] >> 4];
    s += kHex[f.data[i] & 0xF];
  }
  s += '\r';
  return s;
}

bool slcan_parse(const char* line, std::size_t n, proto::CanFrame& out) {
  if (n < 5 || line[0] != 't') return false;
  int id = 0;
  for (int i = 1; i <= 3; ++i) {
    const int v = hex_value(line[i]);
    if (v < 0) return false;
    id = id * 16 + v;
  }
  if (id > 0x7FF) return false;
  const int dlc = hex_value(line[4]);
  if (dlc < 0 || dlc > 8) return false;
  if (n != 5 + 2 * static_cast<std::size_t>(dlc)) return false;
  proto::CanFrame f;
  f.id = static_cast<std::uint16_t>(id);
  f.dlc = static_cast<std::uint8_t>(dlc);
  for (int i = 0; i < dlc; ++i) {
    const int hi = hex_value(line[5 + 2 * i]), lo = hex_value(line[6 + 2 * i]);
    if (hi < 0 || lo < 0) return false;
    f.data[i] = static_cast<std::uint8_t>(hi * 16 + lo);
  }
  out = f;
  return true;
}

bool set_realtime_priority(int priority) {
  if (priority <= 0) return false;
  sched_param sp{};
  sp.sched_priority = std::min(priority, 99);
  return ::pthread_setschedparam(::pthread_self(), SCHED_FIFO, &sp) == 0;
}

void make_raw(int fd) {
  termios tio{};
  if (::tcgetattr(fd, &tio) != 0) {
    throw TransportError(std::string("tcgetattr: ") + errno_text(errno));
  }
  ::cfmakeraw(&tio);
  tio.c_cflag |= CLOCAL | CREAD;
  tio.c_cflag &= ~static_cast<tcflag_t>(CRTSCTS | CSTOPB | PARENB);
  tio.c_iflag &= ~static_cast<tcflag_t>(IXON | IXOFF | IXANY);
  tio.c_cc[VMIN] = 1;
  tio.c_cc[VTIME] = 0;
  if (::tcsetattr(fd, TCSANOW, &tio) != 0) {
    throw TransportError(std::string("tcsetattr: ") + errno_text(errno));
  }
}

namespace {
// The name of the group that owns `path`; empty when it cannot be found.
std::string owning_group(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return {};
  group g{};
  group* found = nullptr;
  std::array<char, 4096> buf{};
  if (::getgrgid_r(st.st_gid, &g, buf.data(), buf.size(), &found) != 0 || found == nullptr) {
    return {};
  }
  return found->gr_name;
}
}  // namespace

std::string port_open_error(const std::string& device, int err) {
  std::string text = "cannot open " + device + ": " + errno_text(err);
  switch (err) {
    case EACCES:
    case EPERM: {
      // Serial ports belong to a group (dialout on Debian, Ubuntu and Fedora; uucp on Arch) whose
      // members may open them; a newcomer's user usually is not in it yet.
      const std::string group = owning_group(device);
      const std::string join = group.empty() || group == "root" ? "dialout" : group;
      text += " (permission: ";
      text += group.empty() || group == "root" ? "serial ports normally belong to the group dialout"
                                               : "the port belongs to the group " + group;
      text +=
          "; add your user to it with `sudo usermod -aG " + join +
          " $USER` and log in again, or install the udev rule 70-vsa-workbench.rules, which the "
          "package puts in /usr/lib/udev/rules.d: docs/user-guide.md)";
      break;
    }
    case ENOENT:
      text +=
          " (no such port: unplugged, or a mistyped name? `ls /dev/serial/by-id` lists the "
          "USB adapters plugged in)";
      break;
    case ENXIO:
    case ENODEV:
      text += " (the device has no driver or was unplugged)";
      break;
    case EISDIR:
      text += " (a directory, not a port)";
      break;
    default:
      break;
  }
  return text;
}

int open_serial_fd(const std::string& device, unsigned baud) {
  if (baud > 3000000) {
    throw TransportError(device + ": baud " + std::to_string(baud) + " is above 3 Mbaud");
  }
  const int fd = ::open(device.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    const int err = errno;
    // TIOCEXCL of another host refuses the open itself (for non-root processes).
    if (err == EBUSY) throw_port_in_use(device);
    throw TransportError(port_open_error(device, err));
  }
  try {
    if (::isatty(fd) == 0) throw TransportError(device + ": not a serial port");
    lock_port_exclusively(fd, device);  // before any setting: the holder's port stays as it is
    make_raw(fd);
    if (baud != 0) {
      const speed_t sp = standard_speed(baud);
      bool ok = false;
      if (sp != 0) {
        termios tio{};
        ok = ::tcgetattr(fd, &tio) == 0 && ::cfsetispeed(&tio, sp) == 0 &&
             ::cfsetospeed(&tio, sp) == 0 && ::tcsetattr(fd, TCSANOW, &tio) == 0;
      } else {
        ok = detail::set_baud_termios2(fd, baud);
      }
      if (!ok) {
        throw TransportError(device + ": cannot set " + std::to_string(baud) +
                             " baud: " + errno_text(errno));
      }
    }
    // USB serial drivers batch bytes for up to 16 ms unless asked not to; ptys have no such flag.
    serial_struct ss{};
    if (::ioctl(fd, TIOCGSERIAL, &ss) == 0) {
      ss.flags |= ASYNC_LOW_LATENCY;
      ::ioctl(fd, TIOCSSERIAL, &ss);
    }
    ::tcflush(fd, TCIOFLUSH);
  } catch (...) {
    ::close(fd);
    throw;
  }
  return fd;
}

std::unique_ptr<Transport> make_serial_transport(const std::string& device, unsigned baud) {
  return std::make_unique<SerialTransport>(device, baud);
}
std::unique_ptr<Transport> make_fd_transport(int fd, const std::string& name) {
  return std::make_unique<SerialTransport>(fd, name);
}
std::unique_ptr<Transport> make_socketcan_transport(const std::string& iface,
                                                    std::uint16_t can_base) {
  return std::make_unique<SocketCanTransport>(iface, can_base);
}
std::unique_ptr<Transport> make_can_fd_transport(int fd, const std::string& name,
                                                 std::uint16_t can_base) {
  return std::make_unique<SocketCanTransport>(fd, name, can_base);
}
std::unique_ptr<Transport> make_slcan_transport(const std::string& device, unsigned baud,
                                                unsigned can_bitrate, std::uint16_t can_base) {
  return std::make_unique<SlcanTransport>(device, baud, can_bitrate, can_base);
}
std::unique_ptr<Transport> make_slcan_fd_transport(int fd, const std::string& name, SlcanRole role,
                                                   unsigned can_bitrate, std::uint16_t can_base) {
  return std::make_unique<SlcanTransport>(fd, name, role, can_bitrate, can_base);
}

}  // namespace vsa::hw
