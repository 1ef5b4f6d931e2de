#pragma once
// Regular (Stokes) waves on constant depth: second-order surface profile and linear kinematics.
// Phase theta = k x - omega t + phase, so the wave travels towards +x; z is measured upwards from
// the still-water level (bottom at z = -h). Pure functions, SI units.

#include "waves/dispersion.hpp"

namespace houle::waves {

/// A regular wave train: first-order amplitude a (m, height H = 2a at first order), wave number k
/// (rad/m), angular frequency omega (rad/s), depth h (m), phase (rad).
struct RegularWave {
  double a;
  double k;
  double omega;
  double h;
  double phase = 0.0;
};

/// Builds a regular wave of height H = 2a, period T and depth h, with k from linear dispersion.
RegularWave make_linear_wave(double height, double period, double h, double phase = 0.0,
                             double g = kStandardGravity);

/// Phase theta = k x - omega t + phase.
double wave_phase(const RegularWave& w, double x, double t);

/// Amplitude of the bound second harmonic of a Stokes second-order wave,
///   a2 = (k a^2 / 4) cosh kh (2 + cosh 2kh) / sinh^3 kh = (k a^2 / 4) (2 + 3 / sinh^2 kh) / tanh
///   kh
/// (the second form, from cosh 2kh = 1 + 2 sinh^2 kh, does not overflow); -> k a^2 / 2 in deep
/// water, and h = +infinity is accepted.
double stokes2_second_harmonic_amplitude(double a, double k, double h);

/// Linear surface elevation eta = a cos(theta).
double linear_eta(const RegularWave& w, double x, double t);

/// Stokes second-order elevation eta = a cos(theta) + a2 cos(2 theta); its mean over a period is
/// zero (both harmonics average out), so the still-water level is conserved.
double stokes2_eta(const RegularWave& w, double x, double t);

/// Velocity (u horizontal, w vertical), m/s.
struct Velocity {
  double u;
  double w;
};

/// Linear (Airy) velocity at (x, z), -h <= z (above z = 0 it is the plain analytic continuation;
/// any stretching is the caller's choice):
///   u = a omega cosh(k(z+h)) / sinh(kh) cos(theta),
///   w = a omega sinh(k(z+h)) / sinh(kh) sin(theta).
Velocity linear_velocity(const RegularWave& w, double x, double z, double t);

} // namespace houle::waves
