#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Table 2's ordering (fixed < greedy < MPC) over many starting layouts, not just the shipped one.

Section 4.2.1 of the paper repositions the UAVs until the fixed path sees every target and
enters no zone. This study does that systematically: each UAV's fixed roll is one of its roll
options (+-30 deg, so fixed control is among greedy's choices, as the paper's argument for
greedy >= fixed assumes); every orbit start on a 100 m grid is flown alone with the fixed
strategy on seeds 1-3 and kept if it never violates a constraint; pairs of kept orbits that
together see all three targets are valid layouts. A random sample of them is flown with fixed,
greedy and MPC N = 3, 5 (seeds 1-3, 50 steps) and the summary printed.

With --long-term-reward G, MPC N = 3, 5 are also flown with the heuristic long-term reward of
discount G (planner.long_term_reward, docs/models.md "A long-term reward").

Usage: docs/studies/fixed_path_layouts.py [--bin build/bin/igmpc] [--layouts 20] [--sample-seed 0]
                                          [--max-doublings D] [--long-term-reward G]
                                          [--work /tmp/igmpc-layouts]
About 4 minutes on 2 cores (6 with --long-term-reward). docs/results.md quotes its output.
"""
import argparse, json, math, os, random, re, statistics, subprocess, sys
from concurrent.futures import ThreadPoolExecutor

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
ROBOT_BLOCK = re.compile(r'  robots \{\n(?:    .*\n|      .*\n)*?  \}\n')


def with_poses(base, robots):
    """The scenario with each robot's (x, y, heading, fixed roll); robots=None drops a robot."""
    blocks = ROBOT_BLOCK.findall(base)
    text = base
    for block, robot in zip(blocks, robots):
        if robot is None:
            text = text.replace(block, '')
            continue
        x, y, heading, roll = robot
        new = re.sub(r'initial_pose \{[^}]*\}',
                     'initial_pose { x: %.1f y: %.1f heading_deg: %.1f roll_deg: 0 }' % (x, y, heading), block)
        new = re.sub(r'fixed_roll_deg: -?[0-9.]+', 'fixed_roll_deg: %g' % roll, new)
        text = text.replace(block, new)
    return text


def fly(args, text, strategy, seed, horizon, tag):
    out = os.path.join(args.work, tag, '%s-%s-%d' % (strategy, horizon, seed))
    if strategy == 'mpc+reward':  # MPC with the long-term reward
        strategy = 'mpc'
        text = text.replace('  planner {\n', '  planner {\n    long_term_reward { discount: %g }\n'
                            % args.long_term_reward, 1)
    os.makedirs(out, exist_ok=True)
    path = os.path.join(out, 'scenario.textproto')
    with open(path, 'w') as f:
        f.write(text)
    command = [args.bin, 'run', path, '--strategy', strategy, '--seed', str(seed), '--steps', '50',
               '--out', out, '--log-level', 'error']
    if strategy == 'mpc':
        command += ['--horizon', str(horizon)]
    if args.max_doublings is not None:
        command += ['--max-doublings', str(args.max_doublings)]
    subprocess.run(command, check=True, stdout=subprocess.DEVNULL)
    with open(os.path.join(out, 'run.json')) as f:
        record = json.load(f)
    seen = {o['target'] for o in record['observations']}
    return record['final_objective_value'], record['constraint_violations'], seen


def valid_orbit(args, base, job):
    robot, cx, cy, roll = job
    radius = 30.0 ** 2 / (9.81 * math.tan(math.radians(abs(roll))))
    found = []
    for heading in (90, -90):
        pose = (cx + radius, cy, heading, roll)
        robots = [pose if i == robot else None for i in range(2)]
        seen, violations = None, 0
        for seed in (1, 2, 3):
            _, v, s = fly(args, with_poses(base, robots), 'fixed', seed, 0,
                          'orbit-%d-%d-%d-%d-%d' % (robot, cx, cy, roll, heading))
            seen = s if seen is None else seen & s
            violations += v
        if violations == 0 and seen:
            found.append((robot, pose, frozenset(seen)))
    return found


def main():
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    if sys.argv[1:] == ['--version']:  # deploy/version.sh: version, commit, tree, build type
        os.execv(os.path.join(ROOT, 'deploy/version.sh'),
                 ['version.sh', os.path.basename(__file__)])
    parser.add_argument('--bin', default=os.path.join(ROOT, 'build/bin/igmpc'))
    parser.add_argument('--scenario', default=os.path.join(ROOT, 'scenarios/geolocation_paper.textproto'))
    parser.add_argument('--layouts', type=int, default=20)
    parser.add_argument('--sample-seed', type=int, default=0)
    parser.add_argument('--max-doublings', type=int)
    parser.add_argument('--long-term-reward', type=float, metavar='G')
    parser.add_argument('--work', default='/tmp/igmpc-layouts')
    args = parser.parse_args()
    with open(args.scenario) as f:
        base = f.read()
    jobs = [(robot, cx, cy, roll) for robot in (0, 1) for roll in (30, -30)
            for cx in range(-400, 501, 100) for cy in range(-250, 651, 100)]
    with ThreadPoolExecutor(os.cpu_count() or 2) as pool:
        orbits = [o for found in pool.map(lambda j: valid_orbit(args, base, j), jobs) for o in found]
    first = [o for o in orbits if o[0] == 0]
    second = [o for o in orbits if o[0] == 1]
    layouts = [(a, b) for a in first for b in second if a[2] | b[2] == {0, 1, 2}]
    print('valid orbits: %d for UAV 0, %d for UAV 1; layouts seeing all targets: %d'
          % (len(first), len(second), len(layouts)))
    random.seed(args.sample_seed)
    sample = random.sample(layouts, min(args.layouts, len(layouts)))
    variants = [('fixed', 0), ('greedy', 1), ('mpc', 3), ('mpc', 5)]
    if args.long_term_reward is not None:
        variants += [('mpc+reward', 3), ('mpc+reward', 5)]
    rows = []
    for index, (a, b) in enumerate(sample):
        text = with_poses(base, [a[1], b[1]])
        row = {}
        for strategy, horizon in variants:
            values = [fly(args, text, strategy, seed, horizon, 'layout-%d' % index) for seed in (1, 2, 3)]
            row[(strategy, horizon)] = (statistics.mean(v[0] for v in values), sum(v[1] for v in values))
        rows.append(row)
        print('layout %2d  UAV0 %s  UAV1 %s  ' % (index, a[1], b[1]) +
              '  '.join('%s N=%d %.4f (%d violations)' % (s, h, *row[(s, h)]) for s, h in variants),
              flush=True)
    fixed, greedy, mpc5 = ('fixed', 0), ('greedy', 1), ('mpc', 5)
    print('greedy > fixed in %d of %d layouts, median ratio %.2f'
          % (sum(r[greedy][0] > r[fixed][0] for r in rows), len(rows),
             statistics.median(r[greedy][0] / r[fixed][0] for r in rows)))
    print('MPC N=5 > greedy in %d of %d layouts, median ratio %.2f'
          % (sum(r[mpc5][0] > r[greedy][0] for r in rows), len(rows),
             statistics.median(r[mpc5][0] / r[greedy][0] for r in rows)))
    for horizon in (3, 5) if args.long_term_reward is not None else ():
        plain, reward = ('mpc', horizon), ('mpc+reward', horizon)
        print('MPC N=%d + reward > MPC N=%d in %d of %d layouts, median ratio %.2f'
              % (horizon, horizon, sum(r[reward][0] > r[plain][0] for r in rows), len(rows),
                 statistics.median(r[reward][0] / r[plain][0] for r in rows)))
    for variant in variants:
        print('mean min eig at 50 steps, %s N=%d: %.4f, violations %d' % (
            variant[0], variant[1], statistics.mean(r[variant][0] for r in rows),
            sum(r[variant][1] for r in rows)))


if __name__ == '__main__':
    main()
