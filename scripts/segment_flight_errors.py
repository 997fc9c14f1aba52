#!/usr/bin/env python3
"""Flight-time errors per reference segment, and the sensor's record, of a run directory.

usage: scripts/segment_flight_errors.py RUN_DIR [RUN_DIR ...]

Reads RUN_DIR/impacts.csv (true and measured rows, docs/recording.md) and RUN_DIR/reference.csv.
The true flight k is t[k] - t[k-1] between true impacts; a segment is a run of impacts whose
reference flights repeat one pattern (period one, then each period-two pattern). For each
segment it prints the RMS of (true flight - reference) over the segment's last half, as
Fig. 7.1's figures are taken, and over all its flights. Then the detections: how many, how many
report no true impact (false), how many true impacts none reports (missed; an impact that ends
the run has no time to be reported and is counted apart), and the delay of each matched
detection after its impact (the matching_k column)."""
import csv
import math
import sys


def read_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def segments(reference):
    """[(first_k, last_k, pattern)]: the reference's flights are periodic of period one or two
    within a segment, so a segment starts where reference[k] differs from reference[k - 2] (the
    two flights of a change, k and k + 1, start one segment)."""
    ks = sorted(reference)
    starts = [ks[0]]
    for k in ks:
        if k - 2 in reference and reference[k] != reference[k - 2] and starts[-1] != k - 1:
            starts.append(k)
    out = []
    for i, first in enumerate(starts):
        last = starts[i + 1] - 1 if i + 1 < len(starts) else ks[-1]
        out.append((first, last, sorted({reference[k] for k in range(first + 1, last + 1)} or {reference[first]})))
    return out


def rms(values):
    return math.sqrt(sum(v * v for v in values) / len(values)) if values else float("nan")


def report(run_dir):
    rows = read_rows(run_dir + "/impacts.csv")
    reference = {int(r["k"]): float(r["reference_flight_s"]) for r in read_rows(run_dir + "/reference.csv")}
    true = [r for r in rows if r["source"] == "true"]
    measured = [r for r in rows if r["source"] == "measured"]
    t = {int(r["k"]): float(r["t_s"]) for r in true}
    # The controller counts detections: its k is the measured k.
    tm = {int(r["k"]): float(r["t_s"]) for r in measured}
    print(run_dir)
    print("  segment    reference flights [s]   RMS error over the last half [s]: true flights by true k,"
          " measured flights by measured k")
    for first, last, pattern in segments({k: v for k, v in reference.items() if k in t}):
        def errors(times):
            return [(times[k] - times[k - 1]) - reference[k] for k in range(max(first, 2), last + 1)
                    if k in times and k - 1 in times]
        true_errors, measured_errors = errors(t), errors(tm)
        print("  %3d-%-3d    %-23s %-10.3g %-10.3g" % (first, last, "/".join("%.3f" % p for p in pattern),
                                                     rms(true_errors[len(true_errors) // 2:]),
                                                     rms(measured_errors[len(measured_errors) // 2:])))
    last_k = max(t) if t else 0
    matched = [r for r in measured if r.get("matching_k", "nan") != "nan"]
    false = len(measured) - len(matched)
    unreported = [int(r["k"]) for r in true if r.get("matching_k", "nan") == "nan"]
    missed = [k for k in unreported if k != last_k]
    delays = [float(r["t_s"]) - t[int(float(r["matching_k"]))] for r in matched]
    print("  detections %d: false %d%s; true impacts %d: missed %d%s%s" % (
        len(measured), false,
        " (at t = " + ", ".join("%.4f s" % float(r["t_s"]) for r in measured
                                if r.get("matching_k", "nan") == "nan") + ")" if false else "",
        len(true), len(missed), " (k = " + ", ".join(map(str, missed)) + ")" if missed else "",
        "; the last, which ends the run, unreported" if last_k in unreported else ""))
    if delays:
        print("  delay after the impact: mean %.2f ms, min %.2f ms, max %.2f ms" % (
            1e3 * sum(delays) / len(delays), 1e3 * min(delays), 1e3 * max(delays)))


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    for directory in sys.argv[1:]:
        report(directory)
