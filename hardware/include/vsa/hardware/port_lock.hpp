#pragma once
// One host per rig: a serial port is opened exclusively (an advisory flock(2), which every tool
// that cooperates honours, and, on a port that is not a pty, TIOCEXCL, which makes the kernel
// refuse further opens by non-root processes), and a second host is refused with the name of the
// holder.
#include <string>

namespace vsa::hw {

// Locks the open tty `fd` (device path `device`); throws TransportError naming the holder (the
// processes that have the device open, from /proc) when another descriptor holds the lock.
void lock_port_exclusively(int fd, const std::string& device);

// Throws the TransportError of a port held by another host, naming the holder if it can.
[[noreturn]] void throw_port_in_use(const std::string& device);

// "pid 123 (vsa-sim)" for every other process with `device` open; empty if none can be seen.
std::string port_holders(const std::string& device);

}  // namespace vsa::hw
