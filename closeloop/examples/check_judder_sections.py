#!/usr/bin/env python3
"""Checks that the synth of the example used the same judder model as the chain's with-T-M stage.

usage: check_judder_sections.py CHAIN_WITH_TM_PARAMETERS.prm SYNTH_PARAMETERS.prm

Compares every entry of the judder sections (Caliper, Excitation, Friction, Geometry, Integrator,
Stop) of two deal.II parameter files as written by `write_used_parameters`. Differences allowed
and why: Excitation/Thermal table (the synth reads a copy of the chain's table). Exit 1 naming
each differing entry otherwise: the data would not be "the chain's with-T-M model".
"""
import sys

SECTIONS = {"Caliper", "Excitation", "Friction", "Geometry", "Integrator", "Stop"}
ALLOWED = {"Excitation/Thermal table"}


def entries(path):
    out, stack = {}, []
    with open(path) as f:
        for line in f:
            s = line.split("#", 1)[0].strip()
            if s.startswith("subsection "):
                stack.append(s[len("subsection "):].strip())
            elif s == "end":
                stack.pop()
            elif s.startswith("set ") and stack and stack[0] in SECTIONS:
                key, _, value = s[4:].partition("=")
                out["/".join(stack + [key.strip()])] = value.strip()
    return out


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    chain, synth = entries(sys.argv[1]), entries(sys.argv[2])
    if not chain:
        sys.exit(f"check_judder_sections.py: no judder entries found in {sys.argv[1]}")
    bad = [k for k in sorted(set(chain) | set(synth))
           if k not in ALLOWED and chain.get(k) != synth.get(k)]
    for k in bad:
        print(f"check_judder_sections.py: {k}: chain '{chain.get(k)}' ({sys.argv[1]}) vs synth "
              f"'{synth.get(k)}' ({sys.argv[2]})", file=sys.stderr)
    if bad:
        sys.exit(1)
    print(f"[make-example] judder sections agree ({len(chain)} entries)", file=sys.stderr)


if __name__ == "__main__":
    main()
