#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Plain MPC against MPC with the heuristic long-term reward, on one geolocation scenario.

For N = 3 and 5 and seeds 1-10 (50 steps), flies the scenario as shipped and with
`planner { long_term_reward { discount: G } }` added (docs/models.md "A long-term reward"), and
prints per variant the mean min eig at the end (with its standard error), the steps whose plan
came after a horizon doubling, the doublings in all, and the mean planning time per step. The
planning time is the median over --repetitions runs of the whole set, the variants interleaved,
so that the load of a shared machine falls on both alike.

Usage: docs/studies/long_term_reward.py [--bin build/bin/igmpc]
           [--scenario scenarios/geolocation_paper.textproto] [--discount 0.9] [--seeds 1-10]
           [--steps 50] [--repetitions 3] [--work /tmp/igmpc-long-term-reward]
About 10 s on 2 cores. docs/results.md ("Long-term reward") quotes its output.
"""
import argparse, json, os, statistics, subprocess, sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def seeds_of(text):
    low, _, high = text.partition('-')
    return list(range(int(low), int(high or low) + 1))


def fly(args, scenario, horizon, seed, tag):
    out = os.path.join(args.work, '%s-N%d-s%d' % (tag, horizon, seed))
    subprocess.run([args.bin, 'run', scenario, '--horizon', str(horizon), '--seed', str(seed),
                    '--steps', str(args.steps), '--out', out, '--log-level', 'error'],
                   check=True, stdout=subprocess.DEVNULL)
    with open(os.path.join(out, 'run.json')) as f:
        return json.load(f)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    if sys.argv[1:] == ['--version']:  # deploy/version.sh: version, commit, tree, build type
        os.execv(os.path.join(ROOT, 'deploy/version.sh'),
                 ['version.sh', os.path.basename(__file__)])
    parser.add_argument('--bin', default=os.path.join(ROOT, 'build/bin/igmpc'))
    parser.add_argument('--scenario',
                        default=os.path.join(ROOT, 'scenarios/geolocation_paper.textproto'))
    parser.add_argument('--discount', type=float, default=0.9)
    parser.add_argument('--seeds', default='1-10')
    parser.add_argument('--steps', type=int, default=50)
    parser.add_argument('--repetitions', type=int, default=3)
    parser.add_argument('--work', default='/tmp/igmpc-long-term-reward')
    args = parser.parse_args()
    os.makedirs(args.work, exist_ok=True)
    with open(args.scenario) as f:
        base = f.read()
    if base.count('  planner {\n') != 1:
        sys.exit('long_term_reward.py: the scenario needs one "  planner {" block')
    rewarded = base.replace('  planner {\n', '  planner {\n    long_term_reward { discount: %g }\n'
                            % args.discount)
    paths = {}
    for tag, text in (('plain', base), ('reward', rewarded)):
        paths[tag] = os.path.join(args.work, tag + '.textproto')
        with open(paths[tag], 'w') as f:
            f.write(text)
    seeds = seeds_of(args.seeds)
    results = {}
    for horizon in (3, 5):
        timings = {tag: [] for tag in paths}
        for repetition in range(args.repetitions):
            for tag, path in paths.items():
                records = [fly(args, path, horizon, seed, tag) for seed in seeds]
                timings[tag].append(statistics.mean(
                    statistics.mean(r['planning_seconds']) for r in records))
                results[(tag, horizon)] = records  # deterministic: any repetition's records
        for tag in paths:
            records = results[(tag, horizon)]
            finals = [r['final_objective_value'] for r in records]
            doubled = [sum(1 for h in r['horizon_steps'] if h > horizon) for r in records]
            doublings = [r['horizon_doublings'] for r in records]
            error = statistics.stdev(finals) / len(finals) ** 0.5 if len(finals) > 1 else 0.0
            results[(tag, horizon, 'row')] = (statistics.mean(finals), error,
                                              statistics.mean(doubled),
                                              statistics.mean(doublings),
                                              1e3 * statistics.median(timings[tag]))
    print('%s, seeds %s, %d steps, discount %g' % (os.path.basename(args.scenario), args.seeds,
                                                   args.steps, args.discount))
    print('| N | planner | min eig | ratio | steps doubled | doublings | mean plan [ms] | time ratio |')
    print('|---|---|---|---|---|---|---|---|')
    for horizon in (3, 5):
        plain = results[('plain', horizon, 'row')]
        for tag, name in (('plain', 'MPC'), ('reward', 'MPC + reward')):
            mean, error, doubled, doublings, milliseconds = results[(tag, horizon, 'row')]
            print('| %d | %s | %.4f ± %.4f | %.2f | %.1f of %d | %.1f | %.3f | %.2f |'
                  % (horizon, name, mean, error, mean / plain[0], doubled, args.steps, doublings,
                     milliseconds, milliseconds / plain[4]))


if __name__ == '__main__':
    main()
