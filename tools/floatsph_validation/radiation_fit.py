"""Added mass and damping from a forced-heave run: the first harmonic of the
hydrodynamic heave force over whole periods, against the heave motion.

The fluid's vertical force on a body forced in heave z(t) (from rest) is,
to first order, F = F_0 - C33 z - a33 z'' - b33 z' with C33 = rho g B (the
hydrostatic restoring of the waterline beam B) and F_0 the static buoyancy.
With z = Re(Z e^{i w t}) and F + C33 z - F_0 = Re(F_h e^{i w t}),
F_h = (w^2 a33 - i w b33) Z, so
    a33 = Re(F_h / Z) / w^2,   b33 = -Im(F_h / Z) / w
(Journee & Massie, "Offshore Hydromechanics" sec. 6.3, forced oscillation)."""
import math

import numpy as np


def whole_periods(t, period, start):
    """(t0, t1): the latest whole number of periods from `start` to the last sample (a
    hundredth of a period short of a whole one counts as whole: the last row of a run
    may fall a step before its end)."""
    t = np.asarray(t, dtype=float)
    end = float(t[-1])
    n = int(math.floor((end - start) / period + 1e-2))
    if n < 1:
        raise ValueError("less than one period after t = %g (the record ends at %g)" % (start, end))
    return end - n * period, end


def _window(t, t0, t1):
    eps = 1e-9 * max(1.0, abs(t1))
    return (t > t0 + eps) & (t <= t1 + eps)


def harmonic(t, y, omega, t0, t1):
    """(mean, complex amplitude Y) of y ~ mean + Re(Y e^{i w t}) by least squares over
    t0 < t <= t1 (half open, so that evenly spaced samples over whole periods weigh every
    phase alike)."""
    t = np.asarray(t, dtype=float)
    y = np.asarray(y, dtype=float)
    keep = _window(t, t0, t1) & np.isfinite(y)
    if keep.sum() < 4:
        raise ValueError("fewer than 4 samples in the window")
    tw = t[keep]
    basis = np.column_stack([np.ones_like(tw), np.cos(omega * tw), np.sin(omega * tw)])
    c, *_ = np.linalg.lstsq(basis, y[keep], rcond=None)
    return c[0], complex(c[1], -c[2])  # A cos + B sin = Re((A - iB) e^{iwt})


def heave_coefficients(t, z, fz, omega, c33, t0, t1):
    """a33, b33 and the pieces of the fit from heave z (from its rest height)
    and the fluid's vertical force fz, over t0..t1."""
    t = np.asarray(t, dtype=float)
    z = np.asarray(z, dtype=float)
    fz = np.asarray(fz, dtype=float)
    _, zc = harmonic(t, z, omega, t0, t1)
    f0, fh = harmonic(t, fz + c33 * z, omega, t0, t1)
    ratio = fh / zc
    keep = _window(t, t0, t1)
    # What the first harmonic and the mean leave of the hydrodynamic force: noise and higher harmonics.
    model = f0 + (fh * np.exp(1j * omega * t[keep])).real
    resid = (fz + c33 * z)[keep] - model
    return {"a33": ratio.real / omega ** 2, "b33": -ratio.imag / omega, "heave_amplitude": abs(zc),
            "force_amplitude": abs(fh), "mean_force": f0,
            "residual_rms": float(np.sqrt(np.mean(resid ** 2)))}


def relative_error(value, reference):
    return value / reference - 1.0
