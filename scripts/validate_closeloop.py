#!/usr/bin/env python3
"""The close-loop's validation matrix on discrepant truths (docs/closeloop.md, "Validation").

usage: validate_closeloop.py BRAKE_JUDDER_EXE WORK_DIR [--jobs N] [--only PATTERN] [--markdown FILE]

Every case is a synthetic run (or a campaign of runs) from `brake-judder synth` whose truth
model differs from the loop's baseline the way a real rig does (Discrepant truth/Seed: the
friction law's reading and coefficients, auxiliary friction, stiffnesses, masses, inertia), with
one undeclared effect or none, then `brake-judder close-loop --fast`. The loop sees only the run
folders. A case passes when:
  - effect cases: the effect is ranked first after calibration and added, its parameter within
    15 % of the truth, no other physical effect added, the held-out error falls, max BPV and BTV
    move toward the measured values (or the report says why not);
  - clean cases: no effect added;
  - outside-library cases: no library effect added, the verdict says "not explained" with the
    expected channel and component in the signature.
Coverage: the fraction of fitted parameters with |fit - truth| <= 2 sigma.
Only the standard library is used (no numpy).
"""
import argparse
import concurrent.futures
import json
import os
import re
import shlex
import subprocess
import sys
import time

SHORT = ['Stop/Initial speed=300', 'Measured run/Tail after standstill=0.2',
         'Measured run/Model output rate=8000', 'Measured run/Cold displacement channels=true']
# Hot stops for the thermal effects (radiation, convection and properties act once the disc is
# hot), with a cooling tail.
HOT = ['Stop/Initial speed=600', 'Measured run/Tail after standstill=3',
       'Measured run/Sample rate=1000', 'Measured run/Model output rate=4000',
       'Measured run/Cold displacement channels=true']


def case(name, effect, params, synth, runs=None, kind='effect', signature=None, loop=None):
    """params: {parameter: truth} compared with the fit (the combination of a transducer's gain
    and offset at the line pressure is compared through 'pressure_reading_error')."""
    return dict(name=name, effect=effect, params=params, synth=synth, runs=runs or [[]],
                kind=kind, signature=signature, loop=loop or [])


def effect_cases(seeds):
    out = []
    for s in seeds:
        d = ['Discrepant truth/Seed=%d' % s]
        out += [
            case('a-tm-%d' % s, 'thermo_mechanical_dtv', {'dtvT_2nd_order_amplitude': 15.0},
                 SHORT + d + ['Effects/Thermo-mechanical DTV/Amplitude=15']),
            case('g-mount-%d' % s, 'caliper_mount_resonance',
                 {'mount_compliance': 20.0, 'mount_frequency': 8.0},
                 SHORT + d + ['Effects/Caliper mount/Compliance=20',
                              'Effects/Caliper mount/Frequency=8',
                              'Effects/Caliper mount/Damping ratio=0.05']),
            case('h-hub-%d' % s, 'hub_runout', {'hub_runout_amplitude': 30.0},
                 SHORT + d + ['Effects/Hub run-out/Amplitude=30', 'Effects/Hub run-out/Phase=60']),
            case('j-transducer-%d' % s, 'transducer_gain_offset',
                 {'pressure_reading_error': 0.05 * 45.0, 'torque_offset': 15.0},
                 [x for x in SHORT if not x.startswith('Measured run/Tail after standstill=')] + d +
                 ['Measured run/Tail after standstill=0.5',
                  'Effects/Transducer gain offset/Pressure gain=1.05',
                  'Effects/Transducer gain offset/Torque offset=15']),
            case('b-radiation-%d' % s, 'disc_radiation', {'emissivity': 0.6},
                 HOT + d + ['Stop/Initial disc temperature=300', 'Effects/Disc radiation/Emissivity=0.6']),
            case('d-convection-%d' % s, 'convection_error', {'convection_scale': 1.6},
                 HOT + d + ['Stop/Initial disc temperature=200', 'Effects/Convection error/Scale=1.6']),
            case('e-heat-share-%d' % s, 'heat_share_error', {'heat_share_scale': 0.85},
                 HOT + d + ['Effects/Heat share error/Scale=0.85']),
            case('f-properties-%d' % s, 'temperature_dependent_properties',
                 {'conductivity_slope': -8e-4, 'specific_heat_slope': 4e-4},
                 HOT + d + ['Stop/Initial disc temperature=200',
                            'Effects/Temperature dependent properties/Conductivity slope=-8e-4',
                            'Effects/Temperature dependent properties/Specific heat slope=4e-4']),
            # Campaigns: fade and the pressure dependence of the pad stiffness are confounded with
            # the calibration in one run (friction curve, caliper stiffness); several stops
            # separate them.
            case('c-fade-campaign-%d' % s, 'friction_fade', {'fade_coefficient': 1.2e-3},
                 d[:] + ['Effects/Friction fade/Coefficient=1.2e-3',
                         'Measured run/Tail after standstill=0.2',
                         'Measured run/Model output rate=8000',
                         'Measured run/Cold displacement channels=true'],
                 runs=[['Stop/Initial speed=300'], ['Stop/Initial speed=450'],
                       ['Stop/Initial speed=300', 'Stop/Initial disc temperature=150']]),
            case('i-pad-campaign-%d' % s, 'pad_stiffness_pressure',
                 {'pad_stiffness_sensitivity': 0.015},
                 SHORT + d + ['Effects/Pad stiffness pressure/Sensitivity=0.015'],
                 runs=[['Stop/Line pressure=25'], ['Stop/Line pressure=35'],
                       ['Stop/Line pressure=45']]),
        ]
    return out


def clean_cases(seeds):
    return [case('clean-%d' % s, None, {}, SHORT + ['Discrepant truth/Seed=%d' % s], kind='clean')
            for s in seeds]


def outside_cases(seeds):
    out = []
    for s in seeds:
        d = ['Discrepant truth/Seed=%d' % s]
        out += [
            case('outside-torque-lag-%d' % s, None, {},
                 SHORT + d + ['Effects/Torque transducer lag/Lag=5'], kind='outside',
                 signature=('torque_Nm', 'order')),
            case('outside-order3-%d' % s, None, {},
                 SHORT + d + ['Effects/Third-order DTV growth/Amplitude=15'], kind='outside',
                 signature=('pressure_bar', 'order 3')),
        ]
    return out


def run(cmd, log):
    with open(log, 'w') as f:
        return subprocess.call(cmd, stdout=f, stderr=subprocess.STDOUT)


def fitted(summary, effect):
    for a in summary.get('added', []):
        if a['effect'] == effect:
            return {re.sub(r'\[.*\]$', '', k): v for k, v in a['parameters'].items()}
    return None


def evaluate(c, exe, work):
    folder = os.path.join(work, c['name'])
    subprocess.call(['rm', '-rf', folder])
    os.makedirs(folder)
    t0 = time.time()
    runs = []
    for i, extra in enumerate(c['runs']):
        rd = os.path.join(folder, 'run%d' % (i + 1))
        args = [exe, 'synth', '--output', rd, '--quiet']
        for s in c['synth'] + extra + ['Measured run/Name=run%d' % (i + 1)]:
            args += ['--set', s]
        if run(args, rd + '.log') != 0:
            return dict(name=c['name'], ok=False, why='synth failed (see %s.log)' % rd)
        runs.append(rd)
    out = os.path.join(folder, 'loop')
    args = [exe, 'close-loop'] + runs + ['--output', out, '--fast', '--quiet',
                                         '--set', 'Close loop/Plots=false'] + c['loop']
    if run(args, out + '.log') != 0:
        return dict(name=c['name'], ok=False, why='close-loop failed (see %s.log)' % out)
    with open(os.path.join(out, 'summary.json')) as f:
        j = json.load(f)
    r = dict(name=c['name'], kind=c['kind'], effect=c['effect'], wall=time.time() - t0,
             loop_wall=j['wall_time_s'], judder_runs=j['judder_runs'], verdict=j['verdict'],
             added=[a['effect'] for a in j['added']], excess=(j['excess_before'], j['excess_after']),
             held_out=(j['excess_before_held_out'], j['excess_after_held_out']), checks={},
             values={}, coverage=[])
    why = []
    if c['kind'] == 'effect':
        first = j['steps'][0]['ranking'][0]['effect'] if j['steps'] else None
        r['checks']['ranked first'] = first == c['effect']
        r['checks']['added'] = c['effect'] in r['added']
        r['checks']['nothing else added'] = all(a == c['effect'] for a in r['added'])
        f = fitted(j, c['effect'])
        within = bool(f)
        for p, truth in c['params'].items():
            if not f:
                break
            if p == 'pressure_reading_error':
                g, o = f['pressure_gain']['value'], f['pressure_offset']['value']
                v = g * 45.0 + o - 45.0
                sg = f['pressure_gain']['sigma'] or 0.0
                so = f['pressure_offset']['sigma'] or 0.0
                sigma = (sg * 45.0 if f['pressure_offset']['unidentified'] else
                         so if f['pressure_gain']['unidentified'] else (sg * 45.0 + so))
            else:
                v, sigma = f[p]['value'], f[p]['sigma']
            r['values'][p] = (v, sigma, truth)
            within = within and abs(v - truth) <= 0.15 * abs(truth)
            if sigma is not None and sigma > 0:
                r['coverage'].append(abs(v - truth) <= 2 * sigma)
        r['checks']['within 15 %'] = within
        r['checks']['held-out error falls'] = j['excess_after_held_out'] < j['excess_before_held_out']
        moves = True
        for run_j in j['runs']:
            b, a = run_j['errors_before']['all'], run_j['errors_after']['all']
            for k in ('bpv', 'btv'):
                unit = 'bar' if k == 'bpv' else 'Nm'
                m = b['max_%s_measured_%s' % (k, unit)]
                before, after = b['max_%s_simulated_%s' % (k, unit)], a['max_%s_simulated_%s' % (k, unit)]
                if None in (m, before, after):
                    continue
                if abs(after - m) > abs(before - m) + 0.005 * abs(m):
                    # allowed only if the report says why
                    moves = moves and any(('max %s' % k.upper()) in n for n in j['notes'])
        r['checks']['BPV/BTV toward measured (or explained)'] = moves
    elif c['kind'] == 'clean':
        r['checks']['no effect added'] = not r['added']
    else:
        r['checks']['no library effect added'] = not r['added']
        v = j['verdict']
        r['checks']['not explained'] = 'not explained' in v
        ch, comp = c['signature']
        r['checks']['signature %s %s' % (ch, comp)] = (ch in v and comp in v)
    r['ok'] = all(r['checks'].values())
    if not r['ok']:
        r['why'] = ', '.join(k for k, v in r['checks'].items() if not v)
    return r


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('exe')
    ap.add_argument('work')
    ap.add_argument('--jobs', type=int, default=2)
    ap.add_argument('--only', default='')
    ap.add_argument('--markdown', default='')
    ap.add_argument('--seeds', default='11,12,13')
    ap.add_argument('--clean-seeds', default='21,22,23,24,25')
    a = ap.parse_args()
    seeds = [int(s) for s in a.seeds.split(',')]
    cases = effect_cases(seeds) + clean_cases([int(s) for s in a.clean_seeds.split(',')]) + \
        outside_cases(seeds[:1])
    if a.only:
        cases = [c for c in cases if re.search(a.only, c['name'])]
    os.makedirs(a.work, exist_ok=True)
    results = []
    with concurrent.futures.ThreadPoolExecutor(max_workers=a.jobs) as ex:
        futures = {ex.submit(evaluate, c, a.exe, a.work): c for c in cases}
        for fut in concurrent.futures.as_completed(futures):
            r = fut.result()
            results.append(r)
            print('%-28s %s %s' % (r['name'], 'PASS' if r['ok'] else 'FAIL', r.get('why', '')),
                  flush=True)
    results.sort(key=lambda r: r['name'])
    cov = [x for r in results for x in r.get('coverage', [])]
    lines = ['| case | verdict | fitted (truth) ± sigma | excess before -> after (held-out) | '
             'judder runs, loop wall [s] | pass |', '|---|---|---|---|---|---|']
    for r in results:
        if 'verdict' not in r:
            lines.append('| %s | %s | | | | FAIL |' % (r['name'], r['why']))
            continue
        vals = '; '.join('%s %.4g (%.4g) ± %s' % (p, v, t, ('%.2g' % s) if s else '-')
                         for p, (v, s, t) in r['values'].items())
        lines.append('| %s | %s | %s | %.3g -> %.3g (%.3g -> %.3g) | %d, %.0f | %s |' % (
            r['name'], r['verdict'][:140].replace('|', '/'), vals, r['excess'][0], r['excess'][1],
            r['held_out'][0], r['held_out'][1], r['judder_runs'], r['loop_wall'],
            'yes' if r['ok'] else 'NO: ' + r['why']))
    n_ok = sum(r['ok'] for r in results)
    lines.append('')
    lines.append('%d of %d cases pass; coverage |fit - truth| <= 2 sigma: %d of %d (%.0f %%).' % (
        n_ok, len(results), sum(cov), len(cov), 100.0 * sum(cov) / max(1, len(cov))))
    text = '\n'.join(lines) + '\n'
    print(text)
    if a.markdown:
        with open(a.markdown, 'w') as f:
            f.write(text)
    return 0 if n_ok == len(results) else 1


if __name__ == '__main__':
    sys.exit(main())
