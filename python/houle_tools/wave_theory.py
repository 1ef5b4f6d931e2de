"""Wave theory for the tools, written once: the linear dispersion relation and group velocity, the
third-order Stokes wavelength (scheme.md 5), Goring's solitary wave and the Su & Mirie run-up on
a wall (scheme.md 6).

This module is the independent check of the C++ one (src/waves/dispersion.hpp, solitary.hpp):
it is code of its own (its third-order root by bisection, where the C++ uses a safeguarded
Newton), and python/tests/test_wave_theory.py
holds the two to the figures the C++ wrote into results/ (wave-analysis.json,
solitary-analysis.json). The validation drivers compare houle's waves with these formulas, so
they must not come from the code under test.
"""
import math

G = 9.81  # gravity of every case of the validations (m/s^2; the C++ kStandardGravity)


def linear_k(omega, h, g=G):
    """The linear wave number k (rad/m) of angular frequency omega (rad/s) in depth h (m):
    Newton on x tanh x = omega^2 h / g, x = k h, from x = y / sqrt(tanh y)."""
    y = omega * omega * h / g
    x = y / math.sqrt(math.tanh(y))
    for _ in range(50):
        f = x * math.tanh(x) - y
        df = math.tanh(x) + x / math.cosh(x) ** 2
        dx = f / df
        x -= dx
        if abs(dx) < 1e-15 * x:
            break
    return x / h


def linear_wavelength(T, h, g=G):
    """The linear wavelength 2 pi / k (m) of period T (s) in depth h (m)."""
    return 2 * math.pi / linear_k(2 * math.pi / T, h, g)


def group_velocity(k, h, g=G):
    """The linear group velocity c_g = (c / 2) (1 + 2 k h / sinh 2 k h), c = sqrt(g tanh(k h) / k)."""
    c = math.sqrt(g * math.tanh(k * h) / k)
    return 0.5 * c * (1.0 + 2.0 * k * h / math.sinh(2.0 * k * h))


def stokes3_L(T, h, a, g=G):
    """The third-order Stokes wavelength (m) of period T and amplitude a (scheme.md 5):
    omega^2 = g k tanh(k h) [1 + (k a)^2 (1 + 1 / sinh^2 kh + 9 / (8 sinh^4 kh))], by bisection on
    the branch below the linear k."""
    omega = 2 * math.pi / T
    k1 = linear_k(omega, h, g)

    def F(k):
        s = math.sinh(k * h)
        return g * k * math.tanh(k * h) * (1 + (k * a) ** 2 * (1 + 1 / s ** 2 + 9 / (8 * s ** 4))) - omega ** 2

    lo, hi = 0.5 * k1, k1
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if F(mid) > 0:
            hi = mid
        else:
            lo = mid
    return 2 * math.pi / (0.5 * (lo + hi))


def long_wave_celerity(depth, g=G):
    """sqrt(g d): the speed of a long wave in water d deep (m/s)."""
    return math.sqrt(g * depth)


def goring(A, h, g=G):
    """Goring's (1978) solitary wave of height A in depth h (scheme.md 6): (kappa, c, T), the
    sech^2 shape kappa = sqrt(3 A / (4 h^3)), the celerity c = sqrt(g (h + A)) and the duration
    of the piston's motion T = 2 (3.80 + A/h) / (kappa c)."""
    kappa = math.sqrt(3 * A / (4 * h ** 3))
    c = math.sqrt(g * (h + A))
    T = 2 * (3.80 + A / h) / (kappa * c)
    return kappa, c, T


def su_mirie(eps):
    """Su & Mirie's (1980) third-order run-up of a solitary wave on a vertical wall, R / h for
    eps = A / h: 2 eps + eps^2 / 2 + 3 eps^3 / 4 (works on numpy arrays too)."""
    return 2 * eps + eps ** 2 / 2 + 0.75 * eps ** 3
