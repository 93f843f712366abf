#!/usr/bin/env bash
# Regenerates the shipped example runs of the close-loop (issue 6) and their close-loop reports:
#
#   closeloop/examples/synthetic-stop-45bar-1200rpm/            the run (SYNTHETIC), T-M from the FE
#   closeloop/examples/synthetic-stop-45bar-1200rpm.synth/      its ground truth (never in the run)
#   closeloop/examples/synthetic-stop-45bar-1200rpm.close-loop/ brake-judder close-loop's report
#   closeloop/examples/synthetic-stop-45bar-1200rpm-paper-tm{,.synth,.close-loop}/
#                                                                the same stop with effect (a) at
#                                                                the paper's magnitude (not our FE's)
#
# usage: closeloop/examples/make-example.sh [--fast] [--keep-work]
#   BRAKE_JUDDER_EXE  the executable (default: build/bin/brake-judder of this checkout)
#   --fast            close-loop reports in screening mode (the committed ones are not --fast)
#
# Steps (docs/closeloop-example.md explains each):
#   1. `brake-judder run` on the embedded default case (the paper's 45 bar / 1200 rpm stop; the
#      whole chain, ~40 s on an idle 2-core machine); its "judder (with T-M)" stage reads the
#      FE's DTV_T table through Excitation/Thermal table: that file is the T-M of the data;
#   2. `brake-judder synth` with the committed synthetic-stop-45bar-1200rpm.prm and --dtvT that
#      table (copied beside the .prm as synthetic-stop-45bar-1200rpm.fe_dtvT.csv with its
#      .meta.json sidecar, so the record replays from the repository root; the synth writes its
#      record folder whole and refuses one holding files it did not write);
#      the judder sections of the synth are checked against the chain's with-T-M stage;
#   3. `brake-judder close-loop` on the run (baseline: the model WITHOUT T-M, all candidates);
#   4. fe_crosscheck.py: the fitted amplitude of effect (a) against the FE's DTV_T;
#   5. the paper-magnitude run: synth with Effects/Thermo-mechanical DTV/Amplitude = half the
#      DTV_T peak-to-peak that the chain's own report says the paper's 12.3 bar would need
#      (summary.json trace_with_tm/dtv_T_needed_for_paper_bpv_um), then close-loop on it.
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
cd "$root"
exe="${BRAKE_JUDDER_EXE:-$root/build/bin/brake-judder}"
py=/usr/bin/python3
fast=()
keep=0
for a in "$@"; do
  case "$a" in
  --fast) fast=(--fast) ;;
  --keep-work) keep=1 ;;
  *) echo "make-example.sh: unknown argument '$a' (expected --fast or --keep-work)" >&2; exit 2 ;;
  esac
done
[ -x "$exe" ] || { echo "make-example.sh: executable '$exe' not found (set BRAKE_JUDDER_EXE)" >&2; exit 2; }
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
work="$(mktemp -d /tmp/brake-judder-example.XXXXXX)"
[ "$keep" = 1 ] || trap 'rm -rf "$work"' EXIT
ex=closeloop/examples
name=synthetic-stop-45bar-1200rpm
paper=$name-paper-tm
commit="$(git -C "$root" rev-parse HEAD 2>/dev/null || echo unknown)"
if [ -n "$(git -C "$root" status --porcelain -- closeloop judder fe_thermal mesher pipeline common \
  ':!closeloop/examples' 2>/dev/null)" ]; then
  commit="$commit (with uncommitted changes)"
fi
log() { echo "[make-example] $*" >&2; }

log "1/5 brake-judder run (default case) -> $work/chain"
"$exe" run --output "$work/chain" >"$work/chain.log" 2>&1 || {
  tail -20 "$work/chain.log" >&2; exit 1; }
dtvT="$(sed -n 's/^ *set Thermal table *= *//p' "$work/chain/judder/with_tm/parameters.prm")"
[ -f "$dtvT" ] || { echo "make-example.sh: the with-T-M stage's Thermal table '$dtvT' not found" >&2; exit 1; }

log "2/5 brake-judder synth -> $ex/$name"
rm -rf "$ex/$name" "$ex/$name.synth" "$ex/$name.close-loop"
fe_table="$ex/$name.fe_dtvT.csv"
cp "$dtvT" "$fe_table"
cp "${dtvT%.csv}.meta.json" "${fe_table%.csv}.meta.json" # radius and angles (docs/formats.md)
"$exe" synth "$ex/$name.prm" --dtvT "$fe_table" --output "$ex/$name" \
  --record "$ex/$name.synth" --quiet
# truth_channels.csv (the true signals, ~0.7 MB) is not committed: the record regenerates it.
rm -f "$ex/$name.synth/truth_channels.csv" "$ex/$name.synth/truth_channels.meta.json"
# The chain's key figures (gain, FE DTV_T, what the paper would need) and where they came from.
"$py" - "$work/chain/summary.json" "$ex/$name.synth/chain_summary.json" "$commit" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
out = {"format": "brake-judder-example-chain/1",
       "note": "excerpt of the summary.json of `brake-judder run` (embedded default case) whose "
               "FE DTV_T table is ../synthetic-stop-45bar-1200rpm.fe_dtvT.csv; written by "
               "closeloop/examples/make-example.sh",
       "commit": sys.argv[3],
       "case": s.get("case"), "figures": s.get("figures"),
       "trace_with_tm": s.get("trace_with_tm")}
json.dump(out, open(sys.argv[2], "w"), indent=2, sort_keys=True)
PY
"$py" "$ex/check_judder_sections.py" "$work/chain/judder/with_tm/parameters.prm" \
  "$ex/$name.synth/parameters.prm"

log "3/5 brake-judder close-loop ${fast[*]} -> $ex/$name.close-loop"
"$exe" close-loop "$ex/$name" --output "$ex/$name.close-loop" "${fast[@]}" \
  >"$work/close-loop.log" 2>&1 || { tail -20 "$work/close-loop.log" >&2; exit 1; }
cp "$work/close-loop.log" "$ex/$name.close-loop/close-loop.log"

log "4/5 cross-check against the FE's DTV_T"
"$py" "$ex/fe_crosscheck.py" "$ex/$name" "$fe_table" \
  "$ex/$name.close-loop/summary.json" "$ex/$name.close-loop/fe_crosscheck" "$commit"

log "5/5 the paper's magnitude -> $ex/$paper"
amp="$("$py" -c 'import json,sys; print(0.5*json.load(open(sys.argv[1]))["trace_with_tm"]["dtv_T_needed_for_paper_bpv_um"])' "$work/chain/summary.json")"
rm -rf "$ex/$paper" "$ex/$paper.synth" "$ex/$paper.close-loop"
"$exe" synth "$ex/$name.prm" --output "$ex/$paper" --record "$ex/$paper.synth" --quiet \
  --set "Effects/Thermo-mechanical DTV/Amplitude=$amp" \
  --set "Measured run/Name=$paper" \
  --set "Measured run/Description=SYNTHETIC run from brake-judder synth, not a measurement: the paper's stop (1200 rpm, 45 bar, 50 C, calibrated DTV0 2:46:0) with effect (a) thermo_mechanical_dtv at the PAPER's magnitude (amplitude $amp um = half the DTV_T peak-to-peak the paper's with-T-M 12.3 bar needs with this model's gain), NOT this project's FE; see docs/closeloop-example.md"
rm -f "$ex/$paper.synth/truth_channels.csv" "$ex/$paper.synth/truth_channels.meta.json"
"$exe" close-loop "$ex/$paper" --output "$ex/$paper.close-loop" "${fast[@]}" \
  >"$work/close-loop-paper.log" 2>&1 || { tail -20 "$work/close-loop-paper.log" >&2; exit 1; }
cp "$work/close-loop-paper.log" "$ex/$paper.close-loop/close-loop.log"

# Keep the committed reports small: the per-sample and per-feature CSVs (1-2 MB, regenerated by
# this script) are dropped, the PNGs quantised to 64 colours (a quarter of the size, the curves
# unchanged to the eye).
for d in "$ex/$name.close-loop" "$ex/$paper.close-loop"; do
  rm -f "$d/channels_before_after.csv" "$d/residual_features.csv" \
    "$d/channels_before_after.meta.json" "$d/residual_features.meta.json"
  [ -s "$d/plot.log" ] || rm -f "$d/plot.log"
  "$py" - "$d"/*.png <<'PY' || log "PNGs not quantised (PIL missing?)"
import sys
from PIL import Image
for f in sys.argv[1:]:
    Image.open(f).convert("RGB").quantize(colors=64, method=Image.Quantize.MEDIANCUT).save(
        f, optimize=True)
PY
done
log "done (code: $commit); work folder $work $([ "$keep" = 1 ] && echo kept || echo removed)"
