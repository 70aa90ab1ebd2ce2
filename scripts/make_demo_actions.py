#!/usr/bin/env python3
"""Regenerates configs/actions/paper_sim_demo.csv: a hand-tuned open-loop command
sequence for the paper scenario that climbs to z = -1 (above every column but
clear of both spheres), turns towards the target and cruises there.

It runs a PD autopilot on its own copy of model (1) with Table II's values and
explicit Euler at dt = 0.1 s (eq. (6)), and prints the commands it used. Replayed
through `auvplan simulate`, the commands reproduce the same path up to the small
effort-penalty bias of the thrust allocation. Standard library only.
"""
import math
import sys

M = [11.5, 19.6, 19.6, 35.3]
KL = [16.0, 17.8, 25.6, 25.4]
KQ = [29.4, 28.3, 26.8, 21.6]
DT = 0.1
TARGET = (10.0, 9.5, -1.0)


def step(eta, nu, tau):
    x, y, z, psi = eta
    u, v, w, r = nu
    c, s = math.cos(psi), math.sin(psi)
    cor = [-M[1] * v * r, M[0] * u * r, 0.0, M[1] * v * u - M[0] * u * v]
    nu_dot = [(tau[i] - cor[i] - (KL[i] + KQ[i] * abs(nu[i])) * nu[i]) / M[i] for i in range(4)]
    eta_n = [x + DT * (c * u - s * v), y + DT * (s * u + c * v), z + DT * w, psi + DT * r]
    eta_n[3] = math.remainder(eta_n[3], 2 * math.pi)
    nu_n = [nu[i] + DT * nu_dot[i] for i in range(4)]
    return eta_n, nu_n


def clamp(a, lo, hi):
    return max(lo, min(hi, a))


def main():
    eta, nu = [0.0, 0.0, -3.0, 0.0], [0.0, 0.0, 0.0, 0.0]
    rows = []
    for k in range(600):
        dx, dy, dz = (TARGET[i] - eta[i] for i in range(3))
        dist = math.hypot(dx, dy)
        if math.sqrt(dx * dx + dy * dy + dz * dz) < 0.3 and abs(nu[0]) < 0.05:
            break
        climbing = eta[2] < -1.3
        heading = math.atan2(dy, dx)
        e_psi = math.remainder(heading - eta[3], 2 * math.pi)
        tau_r = clamp(30.0 * e_psi - 40.0 * nu[3], -15, 15)
        tau_w = clamp(60.0 * dz - 50.0 * nu[2], -40, 40)
        speed = 0.0 if climbing or abs(e_psi) > 0.3 else clamp(0.4 * dist, 0.0, 0.5)
        tau_u = clamp(80.0 * (speed - nu[0]) + (KL[0] + KQ[0] * abs(speed)) * speed, -40, 60)
        tau_v = clamp(-60.0 * nu[1], -20, 20)
        tau = [tau_u, tau_v, tau_w, tau_r]
        rows.append(tau)
        eta, nu = step(eta, nu, tau)
    out = sys.stdout
    out.write("tau_u,tau_v,tau_w,tau_r\n")
    for t in rows:
        out.write(",".join(f"{v:.6f}" for v in t) + "\n")
    print(f"# {len(rows)} steps, final position {[round(v, 3) for v in eta[:3]]}", file=sys.stderr)


if __name__ == "__main__":
    main()
