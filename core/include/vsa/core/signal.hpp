#pragma once
// Time signals: the open-loop motor torque of Section 3 and the external disturbance T_dd.

namespace vsa {

struct Signal {
  enum class Type { kNone, kConstant, kStep, kSine, kChirp };
  Type type = Type::kNone;
  double amplitude = 0.0;     // signal units (N·m for torques)
  double offset = 0.0;        // added to every type but kNone
  double frequency_hz = 1.0;  // sine; chirp start frequency
  double phase_rad = 0.0;     // sine
  double t0 = 0.0;            // s, step time; chirp start
  double f1_hz = 10.0;        // chirp end frequency
  double sweep_s = 4.0;       // s, chirp duration (linear sweep, then holds f1)

  double value(double t) const;
};

}  // namespace vsa
