#!/usr/bin/python3
"""Response of steady::control::FrequencyDetector (docs/control.md).

The detector's formula, evaluated for a sinusoid A*sin(2*pi*f*t + phi) filling the window:
Hann-windowed DFT bins b0 .. N/2 (b0 the first bin above the cutoff), weights 2 (1 at
Nyquist), value = sqrt(16/3 * sum) / N. The curve is the reading over A, its least and
largest value over the phase (the window's position).

    MPLBACKEND=Agg /usr/bin/python3 docs/frequency_response.py   -> docs/figures/frequency-response.png
"""
import math
import os

import matplotlib.pyplot as plt
import numpy as np


def reading(n, dt, cutoff, f, phase):
    t = np.arange(n) * dt
    x = np.sin(2 * math.pi * f * t + phase)
    w = 0.5 - 0.5 * np.cos(2 * math.pi * np.arange(n) / n)
    spectrum = np.fft.fft(w * x)
    b0 = int(math.floor(cutoff * n * dt)) + 1
    energy = 0.0
    for b in range(b0, n // 2 + 1):
        weight = 1.0 if 2 * b == n else 2.0
        energy += weight * abs(spectrum[b]) ** 2
    return math.sqrt(16.0 / 3.0 * energy) / n


def curve(n, dt, cutoff, f_max):
    fs = np.linspace(0.0, f_max, 600)
    phases = np.linspace(0.0, math.pi, 12, endpoint=False)
    lo, hi = [], []
    for f in fs:
        r = [reading(n, dt, cutoff, f, p) for p in phases]
        lo.append(min(r))
        hi.append(max(r))
    return fs, np.array(lo), np.array(hi)


def main():
    designs = [(320, 0.001, 10.0, 40.0, "N = 320, 1 kHz, cutoff 10 Hz (docs example)"),
               (64, 0.001, 50.0, 500.0, "N = 64, 1 kHz, cutoff 50 Hz (up to Nyquist)")]
    fig, axes = plt.subplots(1, 2, figsize=(11, 4))
    for ax, (n, dt, cutoff, f_max, title) in zip(axes, designs):
        fs, lo, hi = curve(n, dt, cutoff, f_max)
        ax.fill_between(fs / cutoff, lo, hi, color="tab:blue", alpha=0.35, label="over the phase")
        ax.plot(fs / cutoff, hi, color="tab:blue", lw=1)
        ax.axvline(1.0, color="k", lw=0.8, ls="--", label="cutoff")
        ax.axvline(0.5, color="tab:red", lw=0.8, ls=":", label="one octave under")
        ax.axhline(0.025, color="tab:red", lw=0.8, label="2.5%")
        octave = hi[fs <= cutoff / 2].max()
        ax.set_title(f"{title}\nmax reading f <= cutoff/2: {octave:.4f}", fontsize=9)
        ax.set_xlabel("f / cutoff")
        ax.set_ylabel("reading / amplitude")
        ax.set_ylim(-0.02, 1.5)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, loc="upper left")
    fig.tight_layout()
    out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "figures",
                       "frequency-response.png")
    fig.savefig(out, dpi=110)
    print(out)


if __name__ == "__main__":
    main()
