#pragma once
// Dispersion relations for regular gravity waves on constant depth (scheme.md 5).
//
//   linear (also the second-order Stokes relation):  omega^2 = g k tanh(kh)
//   third-order Stokes:  omega^2 = g k tanh(kh) [1 + (ka)^2 F(kh)],
//                        F(kh) = (9 + 8 cosh^4 kh - 8 cosh^2 kh) / (8 sinh^4 kh)
//
// All functions are pure, SI units, and accept h = +infinity for deep water.
// Throws std::invalid_argument on non-positive or non-finite inputs.

namespace houle::waves {

/// Gravity used when the caller gives none (scheme.md 7).
inline constexpr double kStandardGravity = 9.81;

/// Eckart's (1951) explicit approximation of the linear wave number, kh ~ y / sqrt(tanh y) with
/// y = omega^2 h / g; error below 5 % at all depths (max 4.98 % near kh ~ 1). Used as Newton's
/// initial guess.
double eckart_wavenumber(double omega, double h, double g = kStandardGravity);

/// Linear wave number k (rad/m) for angular frequency omega (rad/s) and depth h (m):
/// Newton on x tanh x = omega^2 h / g, x = kh, converged to machine precision.
double linear_wavenumber(double omega, double h, double g = kStandardGravity);

/// Linear wavelength L = 2 pi / k for period T (s).
double linear_wavelength(double period, double h, double g = kStandardGravity);

/// Linear angular frequency omega = sqrt(g k tanh(kh)) (the relation read the other way).
double linear_omega(double k, double h, double g = kStandardGravity);

/// Linear phase speed c = omega / k.
double linear_phase_speed(double k, double h, double g = kStandardGravity);

/// Linear group velocity c_g = (c / 2) (1 + 2kh / sinh 2kh).
double linear_group_velocity(double k, double h, double g = kStandardGravity);

/// F(kh) of the third-order relation, written as 1 + 1/sinh^2(kh) + 9/(8 sinh^4(kh)) (the same
/// function as scheme.md 5's form, using cosh^2 = 1 + sinh^2, but free of overflow in deep water).
double stokes3_dispersion_factor(double kh);

/// Third-order Stokes wave number for amplitude a (m) (scheme.md 5). Newton safeguarded by
/// bisection on the branch closest to the linear root (the correction only lowers k). Throws
/// std::domain_error when no root exists on that branch (very steep waves in shallow water, where
/// Stokes theory is not valid anyway).
double stokes3_wavenumber(double omega, double h, double a, double g = kStandardGravity);

/// Third-order Stokes wavelength for period T (s) and amplitude a (m).
double stokes3_wavelength(double period, double h, double a, double g = kStandardGravity);

} // namespace houle::waves
