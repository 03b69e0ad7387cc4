#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Why Table 1's benefit of long horizons shrinks with the process noise, and where.

The paper's Table 1 has R = Trc / Trc(greedy) rise towards 1 as the process noise grows, fastest
for N = 7. This study runs `igmpc experiment table1` (200 steps, 10 trials, fixed, greedy and
N = 3, 7) at k = 1, 2, 4, 8 times the paper's lowest level (0.03 (m/s)^2, 3 (deg/s)^2) in five
variants: B to D each remove one more way the noise level can act, E reads P(0) otherwise:

  A  the shipped scenario: the filter's Q, P(0) (one step of the level's noise) and the robot's
     realised noise all grow with k; the sensor stays the same.
  B  the sensor's variances times k as well. Equations (11)-(14) along a given path then scale
     exactly by k, so whatever is left of the trend comes from the noise actually realised
     (the robot pushed off its plan, estimate errors), not from the predicted covariance.
  C  as B, and the simulated robot follows its controls exactly (--simulated-noise-scale 0):
     the filter and planner still model the level's Q; only the measurement noise is realised.
  D  the shipped sensor and no realised process noise: only the modelled noise grows.
  E  as A, with P(0) the scenario's (the lowest level's) at every level (--initial-covariance
     scenario), the reading of P(0) that does not grow with the noise.

For each it prints R of the EKF's P and of the truth-linearised P (docs/results.md, Table 1),
the standard error of the mean per-trial ratio, and the horizon doublings per mission of N = 7;
then each strategy's o, its mean EKF Trc over its mean truth-linearised Trc: how far the EKF's P
falls below the reference (R of the EKF = R truth-linearised x o_N / o_greedy, exactly).

Usage: docs/studies/table1_noise_trend.py [--bin build/bin/igmpc] [--work runs/noise-trend]
                                          [--trials 10] [--steps 200] [--jobs 2]
About 21 minutes on 2 cores; rerun with the same --work to resume. docs/results.md quotes it.
"""
import argparse, collections, csv, math, os, re, statistics, subprocess, sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCALES = [1, 2, 4, 8]
HORIZONS = [3, 7]


def level(k):
    return '%g/%g' % (0.03 * k, 3 * k)


def scaled_sensor(base, k):
    """The scenario with the sensor's range and bearing variances times k."""
    def scale(match):
        return '%s: %.6f' % (match.group(1), float(match.group(2)) * math.sqrt(k))
    text, count = re.subn(r'(range_stddev|bearing_stddev_deg): ([0-9.]+)', scale, base)
    if count != 2:
        raise SystemExit('expected range_stddev and bearing_stddev_deg once each in the scenario')
    return text


def experiment(args, out, levels, scenario, simulated_noise_scale, initial='one-step'):
    command = [args.bin, 'experiment', 'table1', '--trials', str(args.trials), '--steps',
               str(args.steps), '--horizons', ','.join(map(str, HORIZONS)), '--jobs',
               str(args.jobs), '--noise-levels', ','.join(levels), '--scenario', scenario,
               '--simulated-noise-scale', str(simulated_noise_scale), '--initial-covariance',
               initial, '--out', out]
    print('$ ' + ' '.join(command), flush=True)
    # The experiment's progress lines (trials done, ETA) go to stderr; its table is not needed.
    subprocess.run(command, check=True, stdout=subprocess.DEVNULL)
    cells = collections.defaultdict(dict)  # (level, strategy/horizon) -> trial -> row
    with open(os.path.join(out, 'results.csv')) as f:
        for row in csv.DictReader(f):
            cells[(row['noise_level'], row['strategy'] + '/' + row['horizon'])][row['trial']] = row
    return cells


def summary(cells, lvl, variant, column):
    """R = mean Trc / mean Trc(greedy), and the standard error of the per-trial ratios."""
    greedy, other = cells[(lvl, 'greedy/1')], cells[(lvl, variant)]
    ratio = (statistics.mean(float(r[column]) for r in other.values()) /
             statistics.mean(float(r[column]) for r in greedy.values()))
    per_trial = [float(other[t][column]) / float(greedy[t][column]) for t in other]
    error = statistics.stdev(per_trial) / math.sqrt(len(per_trial)) if len(per_trial) > 1 else 0
    return ratio, error


def main():
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    if sys.argv[1:] == ['--version']:  # deploy/version.sh: version, commit, tree, build type
        os.execv(os.path.join(ROOT, 'deploy/version.sh'),
                 ['version.sh', os.path.basename(__file__)])
    parser.add_argument('--bin', default=os.path.join(ROOT, 'build/bin/igmpc'))
    parser.add_argument('--work', default='runs/noise-trend')
    parser.add_argument('--trials', type=int, default=10)
    parser.add_argument('--steps', type=int, default=200)
    parser.add_argument('--jobs', type=int, default=2)
    args = parser.parse_args()
    os.makedirs(args.work, exist_ok=True)
    shipped = os.path.join(ROOT, 'scenarios/splam_table1.textproto')
    with open(shipped) as f:
        base = f.read()

    results = {}  # (variant, k) -> (cells, level)
    for name, simulated, initial in (('A', 1, 'one-step'), ('D', 0, 'one-step'),
                                     ('E', 1, 'scenario')):
        cells = experiment(args, os.path.join(args.work, name), [level(k) for k in SCALES],
                           shipped, simulated, initial)
        for k in SCALES:
            results[(name, k)] = cells
    for name, simulated in (('B', 1), ('C', 0)):
        for k in SCALES:
            if name == 'B' and k == 1:
                results[(name, k)] = results[('A', 1)]  # the same run
                continue
            scenario = os.path.join(args.work, 'sensor-x%d.textproto' % k)
            with open(scenario, 'w') as f:
                f.write(scaled_sensor(base, k))
            results[(name, k)] = experiment(args, os.path.join(args.work, '%s-x%d' % (name, k)),
                                            [level(k)], scenario, simulated)

    titles = {'A': 'A shipped', 'B': 'B sensor x k', 'C': 'C sensor x k, exact motion',
              'D': 'D exact motion', 'E': 'E P(0) fixed'}
    print('\n| variant | k | level | R N=3 (EKF) | R N=7 (EKF) | R N=7 (truth-lin.) '
          '| doublings N=7 |')
    print('|---|---|---|---|---|---|---|')
    for name in 'ABCDE':
        for k in SCALES:
            cells, lvl = results[(name, k)], level(k)
            r3, e3 = summary(cells, lvl, 'mpc/3', 'trc')
            r7, e7 = summary(cells, lvl, 'mpc/7', 'trc')
            t7, f7 = summary(cells, lvl, 'mpc/7', 'trc_truth_linearised')
            doublings = statistics.mean(float(r['horizon_doublings'])
                                        for r in cells[(lvl, 'mpc/7')].values())
            print('| %s | %d | %s | %.2f +- %.3f | %.2f +- %.3f | %.2f +- %.3f | %.1f |' %
                  (titles[name], k, lvl, r3, e3, r7, e7, t7, f7, doublings))

    strategies = ['fixed/0', 'greedy/1', 'mpc/3', 'mpc/7']
    print('\n| variant | k | ' + ' | '.join('o ' + s for s in strategies) + ' |')
    print('|---|---|' + '---|' * len(strategies))
    for name in 'ABCDE':
        for k in SCALES:
            cells, lvl = results[(name, k)], level(k)
            o = [statistics.mean(float(r['trc']) for r in cells[(lvl, s)].values()) /
                 statistics.mean(float(r['trc_truth_linearised']) for r in cells[(lvl, s)].values())
                 for s in strategies]
            print('| %s | %d | ' % (name, k) + ' | '.join('%.2f' % x for x in o) + ' |')


if __name__ == '__main__':
    main()
