// The rig's main loop: everything runs in thread mode; the interrupts only move bytes (UART
// RX/TX ring buffers) and count encoder overflows. The loop must come round at least a few times
// per telemetry period (at 1 kHz: every ≤ 250 µs); each pass costs a few µs when idle.
#include "board.hpp"
#include "board_port.hpp"
#include "vsa/rig/rig_core.hpp"
#include "vsa/rig/serial_link.hpp"

int main() {
  board::init();
  // This rig's own limits, announced to the host in RigInfo; the host only tightens them.
  vsa::rig::RigConfig config;
  config.encoder_bits = 17;          // counts per revolution = 2^17
  config.torque_limit_Nm = 10.0;     // the drive's |T_pm| limit
  config.watchdog_us = 20000;        // no command for 20 ms while enabled → zero torque
  config.angle_limit_rad = 1.5;      // |θ| fault
  config.velocity_limit_rad_s = 20;  // |θ̇| fault
  // On main's stack (about 400 bytes), never freed: main does not return.
  BoardPort port;
  vsa::rig::RigCore core(port, config);
  vsa::rig::SerialLink link(core, port);
  for (;;) {
    link.poll();  // bytes in → commands applied at once; telemetry when a period is due
    board::hardware_watchdog_kick();
  }
}
