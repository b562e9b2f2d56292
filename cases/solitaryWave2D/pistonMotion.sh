#!/usr/bin/env bash
# The piston's velocity table for a solitary wave of amplitude A on still water of depth H,
# by Goring's (1978) method: the piston moves with the depth-averaged velocity of the wave's
# first-order Boussinesq profile, eta = A sech^2(k (c t - X - x0)), k = sqrt(3 A / (4 H^3)),
# c = sqrt(g (H + A)), so that its velocity is U = dX/dt = c eta / (H + eta), evaluated where
# the piston is, X(t). x0 = 3.8 / k starts the motion where eta = 0.2 % of A (sech^2 3.8) and
# the table ends when the wave's other side is there (k (c t - X - x0) = 3.8), at rest; the
# stroke is then close to Goring's S = sqrt(16 A H / 3). X(t) by RK4, rows every DT s (the
# solver integrates the piecewise-linear velocity exactly). Prints the stroke and the duration
# on stderr.
# Usage: pistonMotion.sh A_OVER_H [H=0.3] [DT=0.005] > constant/pistonMotion.dat
set -euo pipefail
awk -v r="$1" -v H="${2:-0.3}" -v dt="${3:-0.005}" 'BEGIN {
  g = 9.81; A = r * H; k = sqrt(3 * A / (4 * H ^ 3)); c = sqrt(g * (H + A)); x0 = 3.8 / k
  printf "# Piston velocity by Goring (1978) for a solitary wave a/h = %g on h = %g m: a = %g m,\n", r, H, A
  printf "# k = %.6f 1/m, c = sqrt(g (h + a)) = %.6f m/s (pistonMotion.sh %s %s %s).\n", k, c, r, H, dt
  printf "# t (s)  v_x (m/s)  v_y (m/s)\n"
  t = 0; X = 0
  while (k * (c * t - X - x0) < 3.8) {
    printf "%.4f %.8f 0\n", t, U(t, X)
    k1 = U(t, X); k2 = U(t + dt / 2, X + dt / 2 * k1); k3 = U(t + dt / 2, X + dt / 2 * k2); k4 = U(t + dt, X + dt * k3)
    X += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4); t += dt
  }
  printf "%.4f 0 0\n", t
  printf "pistonMotion: a/h %g, stroke %.4f m (Goring'"'"'s sqrt(16 a h / 3) = %.4f m), duration %.3f s\n", r, X, sqrt(16 * A * H / 3), t > "/dev/stderr"
}
function sech2(z) { return 4 / (exp(z) + exp(-z)) ^ 2 }
function U(t, X,   e) { e = A * sech2(k * (c * t - X - x0)); return c * e / (H + e) }'
