#pragma once
// Linear wave-maker theory for a piston paddle (Biesel & Suquet 1951; scheme.md 5):
//   H / S = 2 (cosh 2kh - 1) / (sinh 2kh + 2kh),
// with k from the linear dispersion relation. Limits: H/S -> kh in shallow water (volume balance:
// the stroke displaces S h, the crest of half a wavelength holds H / k) and H/S -> 2 in deep water.
//
// Not implemented: Madsen's (1971) second-order paddle correction that suppresses the spurious free
// second harmonic; it could not be re-derived and verified here, so houle drives the piston with
// the first-order law only (scheme.md 5), and the free second harmonic is a known limitation.

#include "waves/dispersion.hpp"

namespace houle::waves {

/// Biesel's height-to-stroke ratio H/S as a function of kh (> 0), written as
/// 2 tanh(kh) / (1 + 2kh / sinh 2kh), the same function free of overflow in deep water.
double biesel_height_to_stroke(double kh);

/// Full stroke S (m, peak-to-peak paddle excursion) for wave height H (m) at wave number k.
double piston_stroke_for_wavenumber(double height, double k, double h);

/// Full stroke S (m) for wave height H (m), period T (s) and depth h (m), k from linear dispersion.
double piston_stroke(double height, double period, double h, double g = kStandardGravity);

} // namespace houle::waves
