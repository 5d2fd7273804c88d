#pragma once
// Time-step stability limits of the integrators for a damped linear oscillator
// m x'' = -k x - gamma x' (one contact of reduced mass m). Derivations: docs/PHYSICS.md §3.
//
// Velocity Verlet (leapfrog form, damping on the half-step velocity), with w = k/m, c = gamma/m:
//   amplification polynomial  l^2 - (2 - h^2 w - h c) l + (1 - h c);  |l| < 1  iff
//   h^2 w + 2 h c < 4, i.e. h < (sqrt(c^2 + 4 w) - c) / w.
// Newmark purely explicit (paper eq. 3.6), with k* = k h^2 / (2m), g* = gamma h / m (eq. 3.10):
//   stable iff 0 < k* < g* < 2 (strict), i.e. h < min(2 m / gamma, 2 gamma / k); no stable h for
//   gamma = 0 (the paper's eq. 3.14 admits the boundary, where |l| = 1).
namespace tonerdem::kernels {

enum class Integrator { velocity_verlet, newmark_explicit };

/// Largest stable time step (exclusive bound) for the oscillator (k, gamma, m). 0 if none.
double stability_limit(Integrator integrator, double k, double gamma, double m);

/// Spectral radius of the integrator's one-step amplification matrix (independent check of the
/// limit).
double amplification_radius(Integrator integrator, double k, double gamma, double m, double dt);

}  // namespace tonerdem::kernels
