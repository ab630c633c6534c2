#pragma once
// What a board provides to the rig core: implement these against your HAL (STM32 HAL/LL,
// Teensyduino, …) in your own board.cpp. docs/porting.md says how, with the timing each needs.
#include <cstddef>
#include <cstdint>

namespace board {

// Clocks, the UART (or USB CDC), both encoder timers, the drive's PWM/current loop, the µs timer
// and the independent hardware watchdog. Leaves the drive disabled at zero current.
void init();

// Encoder counts since power-up, extended past the timer's 16/32 bits in software (a quadrature
// timer in encoder mode plus an overflow count, or an absolute encoder's multi-turn position).
// Read in well under a period (a few µs); both as close to the same instant as the board allows.
std::int64_t encoder_theta_counts();     // load side, θ
std::int64_t encoder_theta_pm_counts();  // position motor, θ_pm
bool encoders_ok();  // false on a lost signal / index error / absolute-encoder CRC error

// Torque setpoints for the current loops, N·m (the core has already clamped T_pm). 0 = zero
// current. Must not block; takes effect within one PWM period.
void drive_set_torque(double T_pm_Nm, double T_sm_Nm);

// Free-running µs counter (a 32-bit timer at 1 MHz, or DWT->CYCCNT / F_CPU·1e6, or Teensy's
// micros()). Wraps at 2^32; must never stop or step back.
std::uint32_t micros();

// The serial link. uart_write queues a whole frame into the TX ring buffer drained by DMA or the
// TX interrupt, or returns false without queuing anything when it does not fit. uart_read copies
// bytes the RX interrupt/DMA has collected; neither blocks.
bool uart_write(const std::uint8_t* data, std::size_t n);
std::size_t uart_read(std::uint8_t* out, std::size_t cap);

// Feeds the independent hardware watchdog (IWDG on STM32, WDOG on Teensy 4): a main loop that
// hangs is reset by the hardware, and the drive comes up disabled.
void hardware_watchdog_kick();

}  // namespace board
