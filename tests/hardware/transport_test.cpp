// Transports over a pseudo-terminal pair and a socket pair: every kind carries every message.
#include "vsa/hardware/transport.hpp"

#include <gtest/gtest.h>
#include <linux/can.h>
#include <sys/socket.h>
#include <unistd.h>

#include <boost/asio/io_context.hpp>
#include <boost/asio/steady_timer.hpp>
#include <chrono>
#include <csignal>
#include <string>
#include <vector>

#include "vsa/hardware/pty.hpp"

namespace proto = vsa::proto;
using namespace std::chrono_literals;
using vsa::hw::Transport;

namespace {

proto::Message telemetry(std::uint16_t seq) {
  proto::Telemetry t;
  t.seq = seq;
  t.theta = -seq * 1000;
  t.omega_pm = 0;
  t.status = proto::kStatusEnabled;
  return proto::make_message(t);
}
proto::Message command(std::uint16_t seq) {
  proto::Command c;
  c.seq = seq;
  c.flags = proto::kCmdEnable;
  c.torque_pm = static_cast<std::int16_t>(seq);
  return proto::make_message(c);
}

// Runs io until pred() or the (generous) timeout.
template <class P>
bool run_until(boost::asio::io_context& io, P pred, std::chrono::milliseconds timeout = 5000ms) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (!pred() && std::chrono::steady_clock::now() < end) {
    io.run_for(5ms);
    if (io.stopped()) io.restart();
  }
  return pred();
}

// Sends n messages each way between a and b, checks that all arrive in order.
void exchange(Transport& a, Transport& b, boost::asio::io_context& io, int n) {
  std::vector<proto::Message> at_a, at_b;
  std::string err;
  a.async_read([&](const proto::Message& m) { at_a.push_back(m); },
               [&](const std::string& e) { err = e; });
  b.async_read([&](const proto::Message& m) { at_b.push_back(m); },
               [&](const std::string& e) { err = e; });
  for (int i = 0; i < n; ++i) {
    a.write(command(static_cast<std::uint16_t>(i)));
    b.write(telemetry(static_cast<std::uint16_t>(i)));
    if (i % 50 == 0) io.poll();
  }
  ASSERT_TRUE(run_until(io,
                        [&] {
                          return at_a.size() >= static_cast<std::size_t>(n) &&
                                 at_b.size() >= static_cast<std::size_t>(n);
                        }))
      << "a got " << at_a.size() << ", b got " << at_b.size() << " " << err;
  EXPECT_TRUE(err.empty()) << err;
  for (int i = 0; i < n; ++i) {
    ASSERT_EQ(at_b[static_cast<std::size_t>(i)].type, proto::MsgType::kCommand);
    EXPECT_EQ(at_b[static_cast<std::size_t>(i)].command.seq, i);
    ASSERT_EQ(at_a[static_cast<std::size_t>(i)].type, proto::MsgType::kTelemetry);
    EXPECT_EQ(at_a[static_cast<std::size_t>(i)].telemetry.seq, i);
    EXPECT_EQ(at_a[static_cast<std::size_t>(i)].telemetry.theta, -i * 1000);
  }
  EXPECT_EQ(a.counters().decode.rejected(), 0u);
  EXPECT_EQ(b.counters().decode.rejected(), 0u);
  EXPECT_EQ(a.counters().tx_dropped, 0u);
  EXPECT_EQ(b.counters().tx_dropped, 0u);
}

// A write to a port whose other end has gone throws "<name>: write failed … disappeared".
void expect_write_fails_as_gone(Transport& t, const std::string& name) {
  try {
    t.write(command(1));
    ADD_FAILURE() << "a write to a vanished port succeeded";
  } catch (const vsa::hw::TransportError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("write failed"), std::string::npos) << what;
    EXPECT_NE(what.find("disappeared"), std::string::npos) << what;
    EXPECT_NE(what.find(name), std::string::npos) << what;
  }
}

}  // namespace

TEST(TransportSerial, CarriesMessagesBothWaysOverAPty) {
  boost::asio::io_context io;
  vsa::hw::PtyPair pty;
  auto rig = vsa::hw::make_fd_transport(pty.release_master(), "pty-master");
  auto host = vsa::hw::make_serial_transport(pty.slave_path(), 3000000);
  rig->open(io);
  host->open(io);
  exchange(*host, *rig, io, 300);
  EXPECT_GT(host->counters().bytes_rx, 300u * 30u);
}

TEST(TransportSerial, AcceptsNonStandardBaudAndRefusesAbove3M) {
  vsa::hw::PtyPair pty;
  const int fd = vsa::hw::open_serial_fd(pty.slave_path(), 1234567);
  EXPECT_GE(fd, 0);
  ::close(fd);
  EXPECT_THROW(vsa::hw::open_serial_fd(pty.slave_path(), 4000000), vsa::hw::TransportError);
  EXPECT_THROW(vsa::hw::open_serial_fd("/dev/does-not-exist", 115200), vsa::hw::TransportError);
  EXPECT_THROW(vsa::hw::open_serial_fd("/dev/null", 115200), vsa::hw::TransportError);
}

TEST(TransportSerial, PortDisappearingReportsAClearError) {
  boost::asio::io_context io;
  vsa::hw::PtyPair pty;
  auto host = vsa::hw::make_serial_transport(pty.slave_path(), 0);
  host->open(io);
  std::string err;
  host->async_read([](const proto::Message&) {}, [&](const std::string& e) { err = e; });
  io.poll();
  pty.close_master();
  ASSERT_TRUE(run_until(io, [&] { return !err.empty(); }));
  EXPECT_NE(err.find("disappeared"), std::string::npos) << err;
  EXPECT_NE(err.find(pty.slave_path()), std::string::npos) << err;
  EXPECT_FALSE(host->is_open());
  EXPECT_THROW(host->write(command(1)), vsa::hw::TransportError);
}

TEST(TransportSerial, APortThatDisappearsUnderAWriteSaysSoToo) {
  // The bench may write before it reads once the port is gone: the message is the same.
  boost::asio::io_context io;
  vsa::hw::PtyPair pty;
  auto host = vsa::hw::make_serial_transport(pty.slave_path(), 0);
  host->open(io);
  pty.close_master();
  expect_write_fails_as_gone(*host, pty.slave_path());
}

// The in-process virtual rig's link is a socket pair: a write to an end whose peer has gone is
// the same "write failed", not a SIGPIPE that ends the process (the GUI, vsa-sim).
TEST(TransportSerial, AWriteToASocketWhosePeerHasGoneFailsAndTheProcessLives) {
  const auto old = ::signal(SIGPIPE, SIG_DFL);  // as a process that never asked for SIG_IGN
  int sv[2];
  ASSERT_EQ(::socketpair(AF_UNIX, SOCK_STREAM, 0, sv), 0);
  boost::asio::io_context io;
  auto host = vsa::hw::make_fd_transport(sv[0], "host");
  host->open(io);
  ::close(sv[1]);
  expect_write_fails_as_gone(*host, "host");
  EXPECT_FALSE(host->is_open());
  ::signal(SIGPIPE, old);
}

TEST(TransportSerial, InjectedCorruptionIsCaughtByTheReceiver) {
  boost::asio::io_context io;
  vsa::hw::PtyPair pty;
  auto rig = vsa::hw::make_fd_transport(pty.release_master(), "pty-master");
  auto host = vsa::hw::make_serial_transport(pty.slave_path(), 0);
  rig->open(io);
  host->open(io);
  rig->set_impairments({0.0, 0.3, 7});
  std::size_t got = 0;
  host->async_read([&](const proto::Message&) { ++got; }, [](const std::string&) {});
  for (int i = 0; i < 400; ++i) {
    rig->write(telemetry(static_cast<std::uint16_t>(i)));
    if (i % 50 == 0) io.poll();
  }
  const auto corrupted = rig->counters().tx_corrupted;
  ASSERT_GT(corrupted, 50u);
  ASSERT_TRUE(run_until(io, [&] { return got + host->counters().decode.rejected() >= 400; }));
  EXPECT_EQ(got, 400 - corrupted);  // every damaged frame dropped, every good one delivered
  EXPECT_GE(host->counters().decode.rejected(), corrupted);
}

TEST(TransportCan, SocketPairStandsInForSocketCan) {
  int sv[2];
  ASSERT_EQ(::socketpair(AF_UNIX, SOCK_SEQPACKET, 0, sv), 0);
  boost::asio::io_context io;
  auto a = vsa::hw::make_can_fd_transport(sv[0], "can-a");
  auto b = vsa::hw::make_can_fd_transport(sv[1], "can-b");
  a->open(io);
  b->open(io);
  exchange(*a, *b, io, 300);
}

TEST(TransportCan, ForeignAndExtendedFramesAreIgnored) {
  int sv[2];
  ASSERT_EQ(::socketpair(AF_UNIX, SOCK_SEQPACKET, 0, sv), 0);
  boost::asio::io_context io;
  auto b = vsa::hw::make_can_fd_transport(sv[1], "can-b");
  b->open(io);
  std::size_t got = 0;
  b->async_read([&](const proto::Message&) { ++got; }, [](const std::string&) {});
  can_frame other{};
  other.can_id = 0x7E0;
  other.can_dlc = 8;
  ASSERT_EQ(::write(sv[0], &other, sizeof other), static_cast<ssize_t>(sizeof other));
  can_frame ext{};
  ext.can_id = 0x108 | CAN_EFF_FLAG;
  ext.can_dlc = 8;
  ASSERT_EQ(::write(sv[0], &ext, sizeof ext), static_cast<ssize_t>(sizeof ext));
  ASSERT_TRUE(run_until(io, [&] { return b->counters().foreign >= 2; }));
  EXPECT_EQ(got, 0u);
  ::close(sv[0]);
}

TEST(TransportCan, NoSuchInterfaceIsAClearError) {
  boost::asio::io_context io;
  auto t = vsa::hw::make_socketcan_transport("vsa-no-such-can");
  try {
    t->open(io);
    FAIL() << "opened a CAN interface that does not exist";
  } catch (const vsa::hw::TransportError& e) {
    EXPECT_NE(std::string(e.what()).find("vsa-no-such-can"), std::string::npos) << e.what();
  }
}

TEST(TransportSlcan, HostAndAdapterOverAPty) {
  boost::asio::io_context io;
  vsa::hw::PtyPair pty;
  auto adapter = vsa::hw::make_slcan_fd_transport(pty.release_master(), "slcan-adapter",
                                                  vsa::hw::SlcanRole::kAdapter);
  auto host = vsa::hw::make_slcan_transport(pty.slave_path(), 0);
  adapter->open(io);
  host->open(io);
  exchange(*host, *adapter, io, 200);
  EXPECT_EQ(host->counters().adapter_errors, 0u);
}

TEST(TransportSlcan, FormatAndParse) {
  proto::CanFrame f;
  f.id = 0x10A;
  f.dlc = 3;
  f.data[0] = 0xAB;
  f.data[1] = 0x01;
  f.data[2] = 0xF0;
  EXPECT_EQ(vsa::hw::slcan_format(f), "t10A3AB01F0\r");
  proto::CanFrame g;
  ASSERT_TRUE(vsa::hw::slcan_parse("t10A3AB01F0", 11, g));
  EXPECT_EQ(g.id, 0x10A);
  EXPECT_EQ(g.dlc, 3);
  EXPECT_EQ(g.data[2], 0xF0);
  EXPECT_FALSE(vsa::hw::slcan_parse("t10A3AB01F", 10, g));   // short
  EXPECT_FALSE(vsa::hw::slcan_parse("t10A9AB01F0", 11, g));  // dlc 9
  EXPECT_FALSE(vsa::hw::slcan_parse("t8003AB01F0", 11, g));  // id > 0x7FF
  EXPECT_FALSE(vsa::hw::slcan_parse("t10A3AB0xF0", 11, g));  // not hex
}

// Issue 19, item 6: the CAN and SLCAN branches no other test reached.

TEST(TransportCan, RtrErrorOverlongAndTornRecordsAreForeign) {
  int sv[2];
  ASSERT_EQ(::socketpair(AF_UNIX, SOCK_SEQPACKET, 0, sv), 0);
  boost::asio::io_context io;
  auto b = vsa::hw::make_can_fd_transport(sv[1], "can-b");
  b->open(io);
  std::size_t got = 0;
  b->async_read([&](const proto::Message&) { ++got; }, [](const std::string&) {});
  // Each in the protocol's id range (base + 8·type), so only the flag or the length refuses it.
  const canid_t id = proto::kDefaultCanBase + 8 * static_cast<canid_t>(proto::MsgType::kTelemetry);
  can_frame rtr{};
  rtr.can_id = id | CAN_RTR_FLAG;
  rtr.can_dlc = 8;
  can_frame err{};
  err.can_id = id | CAN_ERR_FLAG;
  err.can_dlc = 8;
  can_frame overlong{};
  overlong.can_id = id;
  overlong.can_dlc = 9;
  for (const can_frame* f : {&rtr, &err, &overlong}) {
    ASSERT_EQ(::write(sv[0], f, sizeof *f), static_cast<ssize_t>(sizeof *f));
  }
  const char torn[10] = {};  // not a whole struct can_frame
  ASSERT_EQ(::write(sv[0], torn, sizeof torn), static_cast<ssize_t>(sizeof torn));
  ASSERT_TRUE(run_until(io, [&] { return b->counters().foreign >= 4; }));
  EXPECT_EQ(b->counters().foreign, 4u);
  EXPECT_EQ(b->counters().decode.rejected(), 0u) << "refused before the decoder";
  EXPECT_EQ(got, 0u);
  ::close(sv[0]);
}

TEST(TransportCan, AFullSocketDropsWholeMessagesAndCountsThem) {
  int sv[2];
  ASSERT_EQ(::socketpair(AF_UNIX, SOCK_SEQPACKET, 0, sv), 0);
  const int small = 4096;
  ASSERT_EQ(::setsockopt(sv[0], SOL_SOCKET, SO_SNDBUF, &small, sizeof small), 0);
  boost::asio::io_context io;
  auto a = vsa::hw::make_can_fd_transport(sv[0], "can-a");
  a->open(io);
  // Nobody reads sv[1]: the socket fills, and writes are dropped (EAGAIN), never thrown.
  int written = 0;
  while (a->counters().tx_dropped == 0 && written < 100000) {
    ASSERT_NO_THROW(a->write(command(static_cast<std::uint16_t>(written))));
    ++written;
  }
  ASSERT_GT(a->counters().tx_dropped, 0u) << "the socket never filled";
  // What did get through is whole: the peer decodes every message it finds, with no rejection.
  auto b = vsa::hw::make_can_fd_transport(sv[1], "can-b");
  b->open(io);
  std::vector<proto::Message> at_b;
  b->async_read([&](const proto::Message& m) { at_b.push_back(m); }, [](const std::string&) {});
  run_until(
      io, [&] { return false; }, 200ms);
  ASSERT_FALSE(at_b.empty());
  EXPECT_EQ(b->counters().decode.rejected(), 0u);
  for (std::size_t i = 1; i < at_b.size(); ++i) {
    EXPECT_GT(at_b[i].command.seq, at_b[i - 1].command.seq);
  }
}

TEST(TransportSlcan, ABitRateWithoutAnSlcanCodeIsRefusedAtOpen) {
  boost::asio::io_context io;
  vsa::hw::PtyPair pty;
  auto host = vsa::hw::make_slcan_transport(pty.slave_path(), 0, 300000);
  try {
    host->open(io);
    FAIL() << "opened SLCAN at 300 kbit/s";
  } catch (const vsa::hw::TransportError& e) {
    EXPECT_NE(std::string(e.what()).find("SLCAN has no code for a CAN bit rate of 300000"),
              std::string::npos)
        << e.what();
  }
}

TEST(TransportSlcan, TheHostsLineParserCountsBellsOverlongAndForeignLines) {
  boost::asio::io_context io;
  vsa::hw::PtyPair pty;
  auto host = vsa::hw::make_slcan_transport(pty.slave_path(), 0);
  host->open(io);
  std::size_t got = 0;
  host->async_read([&](const proto::Message&) { ++got; }, [](const std::string&) {});
  const int adapter = pty.master_fd();
  auto say = [&](const std::string& s) {
    ASSERT_EQ(::write(adapter, s.data(), s.size()), static_cast<ssize_t>(s.size()));
  };
  say("t10\a");  // an error answer mid-line: counted, and the line is dropped
  ASSERT_TRUE(run_until(io, [&] { return host->counters().adapter_errors == 1; }));
  say(std::string(40, 'A') + "\r");  // longer than any SLCAN line: foreign, not parsed
  ASSERT_TRUE(run_until(io, [&] { return host->counters().foreign == 1; }));
  say("z\rZ\r\r");  // transmit acknowledgements and an "ok": nothing to count
  say("V1013\r");   // a version answer: not a frame
  ASSERT_TRUE(run_until(io, [&] { return host->counters().foreign == 2; }));
  say("t10AZZ\r");  // a frame line that does not parse
  ASSERT_TRUE(run_until(io, [&] { return host->counters().foreign == 3; }));
  EXPECT_EQ(host->counters().adapter_errors, 1u);
  EXPECT_EQ(got, 0u);
}

TEST(TransportSlcan, TheAdapterAnswersVersionSerialAndRefusesUnknownCommands) {
  boost::asio::io_context io;
  vsa::hw::PtyPair pty;
  auto adapter = vsa::hw::make_slcan_fd_transport(pty.release_master(), "slcan-adapter",
                                                  vsa::hw::SlcanRole::kAdapter);
  adapter->open(io);
  adapter->async_read([](const proto::Message&) {}, [](const std::string&) {});
  const int host = vsa::hw::open_serial_fd(pty.slave_path(), 0);
  auto ask = [&](const std::string& q) {
    EXPECT_EQ(::write(host, q.data(), q.size()), static_cast<ssize_t>(q.size()));
    std::string answer;
    run_until(io, [&] {
      char buf[64];
      const ssize_t n = ::read(host, buf, sizeof buf);
      if (n > 0) answer.append(buf, static_cast<std::size_t>(n));
      return !answer.empty() && (answer.back() == '\r' || answer.back() == '\a');
    });
    return answer;
  };
  EXPECT_EQ(ask("V\r"), "V1013\r");
  EXPECT_EQ(ask("v\r"), "vSTM32\r");
  EXPECT_EQ(ask("N\r"), "NVSA0\r");
  EXPECT_EQ(ask("S8\r"), "\r");
  EXPECT_EQ(ask("X\r"), "\a");
  EXPECT_EQ(adapter->counters().foreign, 1u) << "the unknown command";
  ::close(host);
}
