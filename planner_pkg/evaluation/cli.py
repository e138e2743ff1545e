"""`planner-eval`: measure the planners the way the paper and TidyBot did.

Subcommands (each writes DIR/results.json, DIR/report.md and DIR/report.png):
  single   plan the unseen objects of TidyBot-format scenarios under one preference
  dynamic  interrupt after a seeded number of steps with a new request, replan, score
  gate     the semantic gate on sentence pairs (rephrasing or new request)
  replay   TidyBot's summarisation pipeline through its recorded davinci replies
  compare  every prompting strategy of one backend on both protocols: the paper's table
"""

from __future__ import annotations

import argparse
import datetime
import logging
import os
import sys
from typing import Any, Dict, Optional, Sequence

from planner_pkg.core.backends import (
    BACKENDS,
    OFFLINE,
    backend_names,
    get_backend,
    llm_from_settings,
    make_planner,
    resolve_backend,
    settings,
    summarize,
)
from planner_pkg.core.data import DataError, dataset_path, load_pairs, load_scenarios
from planner_pkg.core.errors import LLMError
from planner_pkg.core.prompts import strategies, strategy_template
from planner_pkg.evaluation.report import gate_chart, markdown_table, write_report
from planner_pkg.evaluation.runner import PREFERENCE_MODES, run_dynamic, run_replay, run_single

LOG = logging.getLogger('planner_eval')

# The paper's open-loop TidyBot figures (conflicting, refined); per-strategy figures live in
# each strategy's prompt front matter (`paper:`). From docs/DESIGN.md.
PAPER_OPEN_LOOP = (0.326, 0.25)


def _default_out(command: str) -> str:
    stamp = datetime.datetime.now().strftime('%Y%m%d-%H%M%S')
    return os.path.join('eval_results', f'{command}-{stamp}')


def _add_common(parser: argparse.ArgumentParser, command: str) -> None:
    parser.add_argument('--out', default=None, metavar='DIR',
                        help='folder for results.json, report.md and report.png '
                             f'(default: eval_results/{command}-<timestamp>)')
    parser.add_argument('--limit', type=int, default=None, metavar='N',
                        help='evaluate only the first N entries (quick checks)')
    parser.add_argument('--no-progress', action='store_true',
                        help='do not draw the progress bar')
    parser.add_argument('-v', '--verbose', action='store_true', help='log at DEBUG level')


def _add_planner(parser: argparse.ArgumentParser) -> None:
    backends = ', '.join(f'{name} ({b.summary})' for name, b in BACKENDS.items())
    parser.add_argument('--backend', default=OFFLINE, choices=backend_names(),
                        help=f'planner backend (default {OFFLINE}): auto (gemini when '
                             f'GEMINI_API_KEY/GOOGLE_API_KEY is set, else {OFFLINE}), '
                             f'{backends}')
    parser.add_argument('--strategy', default='few_shot', choices=strategies(),
                        help='prompting strategy of an LLM backend (default few_shot)')
    parser.add_argument('--self-repair', action='store_true',
                        help='run the self-repair post-pass on every LLM plan')
    parser.add_argument('--preference', default='human', choices=PREFERENCE_MODES,
                        help='the preference planned under: human (the annotator notes, '
                             'default), summary (summarised from the seen examples by the '
                             'same backend), examples (the seen examples only)')
    for setting in settings():  # every backend setting, from the registry
        flags = ['--' + setting.name.replace('_', '-')]
        if setting.name == 'scripted_file':
            flags.append('--llm-file')  # the name used before the registry
        parser.add_argument(*flags, dest=setting.name, type=setting.kind, default=None,
                            choices=setting.choices or None, help=setting.help)
    parser.add_argument('--cache', default=None, metavar='SQLITE',
                        help='persistent reply cache: a rerun costs no LLM calls')
    parser.add_argument('--samples', type=int, default=None,
                        help='samples of a voting strategy (default: its front matter, '
                             'e.g. 5 for self_consistency)')
    parser.add_argument('--choice', default='generate', choices=('generate', 'score'),
                        help='generate (default): parse the reply; score: pick each '
                             "receptacle by the model's log-probability of the call "
                             '(a strategy with scoring, e.g. few_shot, and a backend that '
                             'scores, e.g. local)')


def _add_protocols(sub) -> None:
    """Add `single` and `dynamic`: the two planning protocols."""
    single = sub.add_parser('single', help='single-preference accuracy (TidyBot benchmark)',
                            description='Plan the unseen objects of each scenario and score '
                                        'them against unseen_placements (mean over scenarios).')
    single.add_argument('--scenarios', default=None, metavar='PATH',
                        help='TidyBot-format scenarios (default: the shipped benchmark)')
    _add_planner(single)
    _add_common(single, 'single')

    dynamic = sub.add_parser('dynamic', help='a new request mid-task: closed vs open loop',
                             description='Plan, execute a seeded random number k of steps '
                                         '(1 <= k < n), apply updated_annotator_notes, replan '
                                         'the rest with what is placed, and score every '
                                         'unseen object against updated_placements; the '
                                         'open-loop baseline keeps the first plan.')
    dynamic.add_argument('--scenarios', default=None, metavar='PATH',
                         help='dynamic-format scenarios (default: the shipped dynamic_dev)')
    dynamic.add_argument('--seed', type=int, default=0,
                         help='seed of the interruption points (default 0)')
    _add_planner(dynamic)
    _add_common(dynamic, 'dynamic')


def _add_checks(sub) -> None:
    """Add `gate` and `replay`: the gate's pairs and TidyBot's recorded pipeline."""
    gate = sub.add_parser('gate', help='semantic-gate accuracy on sentence pairs',
                          description='Decide for each pair whether the second sentence only '
                                      'rephrases the first; compare with the cosine baseline.')
    gate.add_argument('--pairs', default=None, metavar='PATH',
                      help='sentence-pair file (default: the shipped semantic_pairs_dev)')
    _add_common(gate, 'gate')

    replay = sub.add_parser('replay', help="TidyBot's pipeline on its recorded replies",
                            description="Replay TidyBot's summarisation pipeline through the "
                                        'replay backend (exact prompts); it should give '
                                        "TidyBot's published 0.912 unseen accuracy.")
    replay.add_argument('--completions', default=None, metavar='PATH',
                        help='recorded replies (default: the shipped davinci_completions.json)')
    replay.add_argument('--scenarios', default=None, metavar='PATH',
                        help='TidyBot scenarios (default: the shipped benchmark)')
    _add_common(replay, 'replay')


def _add_compare(sub) -> None:
    """Add `compare`: every strategy on both protocols, one paper-shaped table."""
    compare = sub.add_parser(
        'compare', help="every strategy on both protocols: the paper's table",
        description='Run `single` and `dynamic` for each prompting strategy of one backend and '
                    "write one table shaped like the paper's (rows: strategies; columns: "
                    "single-preference, conflicting and refined accuracy), with the paper's "
                    'gemini-1.0-pro figures beside them. The offline embedding backend has '
                    'no strategies and gives one row.')
    compare.add_argument('--scenarios', default=None, metavar='PATH',
                         help='TidyBot-format scenarios (default: the shipped benchmark)')
    compare.add_argument('--dynamic-scenarios', default=None, metavar='PATH',
                         help='dynamic-format scenarios (default: the shipped dynamic_dev)')
    compare.add_argument('--strategies', default=','.join(strategies()),
                         help='comma-separated strategies (default: all five)')
    compare.add_argument('--seed', type=int, default=0,
                         help='seed of the interruption points (default 0)')
    _add_planner(compare)
    _add_common(compare, 'compare')


def build_parser() -> argparse.ArgumentParser:
    """Return the argument parser of `planner-eval`."""
    parser = argparse.ArgumentParser(
        prog='planner-eval', description=__doc__.split('\n\n')[0],
        formatter_class=argparse.RawDescriptionHelpFormatter,
        epilog='Run `planner-eval <subcommand> --help` for the options of each.')
    sub = parser.add_subparsers(dest='command', required=True, metavar='subcommand')

    _add_protocols(sub)
    _add_checks(sub)
    _add_compare(sub)
    return parser


def _planner_and_summarizer(args: argparse.Namespace):
    backend, _ = resolve_backend(args.backend)
    args.backend = backend
    llm = None
    planner_options: Dict[str, Any] = {}
    if args.samples:
        planner_options['samples'] = args.samples
    if args.choice != 'generate':
        planner_options['choice'] = args.choice
    if get_backend(backend).generative:
        llm = llm_from_settings(backend, vars(args), cache=args.cache)
    planner = make_planner(backend, strategy=args.strategy, self_repair=args.self_repair,
                           llm=llm, **planner_options)

    def summarizer(examples, receptacles):
        return summarize(examples, receptacles, backend=backend, llm=llm)

    return planner, summarizer


def _scenarios(path: Optional[str], default: str, limit: Optional[int]):
    scenarios = load_scenarios(path or dataset_path(default))
    return scenarios[:limit] if limit else scenarios


def _label(args: argparse.Namespace) -> str:
    if not get_backend(args.backend).generative:
        return f'{args.backend} (offline)'
    return f'{args.backend} {args.strategy}' + (' + self-repair' if args.self_repair else '')


def cmd_single(args: argparse.Namespace) -> Dict[str, Any]:
    """Run `planner-eval single`."""
    scenarios = _scenarios(args.scenarios, 'tidybot', args.limit)
    planner, summarizer = _planner_and_summarizer(args)
    results = run_single(scenarios, planner, preference=args.preference,
                         summarizer=summarizer, progress=not args.no_progress)
    agg = results['aggregated']
    label = _label(args)
    markdown = (f'Single-preference placement accuracy, unseen objects, {agg["scenarios"]} '
                f'scenarios ({args.preference} preference)\n\n')
    markdown += markdown_table(['method', 'preference', 'accuracy', 'object accuracy'],
                               [[label, args.preference, agg['accuracy'],
                                 agg['object_accuracy']]])
    markdown += '\nBy tag\n\n' + markdown_table(
        ['tag', 'n', 'accuracy'],
        [[t, v['n'], v['accuracy']] for t, v in agg['by_tag'].items()])
    chart = {t: {label: v['accuracy']} for t, v in agg['by_tag'].items()}
    chart['all'] = {label: agg['accuracy']}
    return _finish(args, 'single', results, markdown, chart,
                   f'single preference ({args.preference}): {label}')


def cmd_dynamic(args: argparse.Namespace) -> Dict[str, Any]:
    """Run `planner-eval dynamic`."""
    scenarios = _scenarios(args.scenarios, 'dynamic_dev', args.limit)
    planner, summarizer = _planner_and_summarizer(args)
    results = run_dynamic(scenarios, planner, seed=args.seed, preference=args.preference,
                          summarizer=summarizer, progress=not args.no_progress)
    agg = results['aggregated']
    kinds = list(agg['by_kind'])
    label = _label(args)
    markdown = (f'Dynamic preference (new request mid-task), {agg["scenarios"]} scenarios, '
                f'seed {args.seed}\n\n')
    markdown += markdown_table(
        ['method'] + kinds + ['all'],
        [['open loop (ignores the update)'] + [agg['by_kind'][k]['open_loop_accuracy']
                                              for k in kinds] + [agg['open_loop_accuracy']],
         [f'closed loop, {label}'] + [agg['by_kind'][k]['accuracy'] for k in kinds]
         + [agg['accuracy']]])
    chart = {k: {'open loop': agg['by_kind'][k]['open_loop_accuracy'],
                 'closed loop': agg['by_kind'][k]['accuracy']} for k in kinds}
    chart['all'] = {'open loop': agg['open_loop_accuracy'], 'closed loop': agg['accuracy']}
    return _finish(args, 'dynamic', results, markdown, chart, f'dynamic: {label}')


def cmd_gate(args: argparse.Namespace) -> Dict[str, Any]:
    """Run `planner-eval gate` (the gate's own evaluation, written through the report)."""
    from planner_pkg.evaluation.gate_eval import run_gate_eval

    pairs = load_pairs(args.pairs or dataset_path('semantic_pairs_dev'))
    if args.limit:
        pairs = pairs[:args.limit]
    results, markdown = run_gate_eval(pairs)
    return _finish(args, 'gate', results, markdown, gate_chart(results), 'semantic gate')


def cmd_replay(args: argparse.Namespace) -> Dict[str, Any]:
    """Run `planner-eval replay`."""
    from planner_pkg.core.grounding import Grounder

    scenarios = _scenarios(args.scenarios, 'tidybot', args.limit)
    llm = llm_from_settings('replay', {'scripted_file': args.completions or ''})
    results = run_replay(scenarios, llm, grounder=Grounder(), progress=not args.no_progress)
    agg = results['aggregated']
    markdown = (f"TidyBot summarisation pipeline replayed from {llm.model} recordings, "
                f"unseen objects, {agg['scenarios']} scenarios\n\n")
    markdown += markdown_table(
        ['method', 'accuracy', 'published'],
        [['TidyBot summarisation (replay, as parsed)', agg['accuracy'], 0.912],
         ['same replies, grounded to scene names', agg['grounded_accuracy'], None]])
    if agg['errors']:
        markdown += f"\n{agg['errors']} scenario(s) had no recorded reply (scored 0).\n"
    chart = {'replay': {'accuracy': agg['accuracy']},
             'grounded': {'accuracy': agg['grounded_accuracy']},
             'published': {'accuracy': 0.912}}
    return _finish(args, 'replay', results, markdown, chart, 'TidyBot replay')


def cmd_compare(args: argparse.Namespace) -> Dict[str, Any]:
    """Run `planner-eval compare`: single and dynamic per strategy, one paper-shaped table."""
    single_set = _scenarios(args.scenarios, 'tidybot', args.limit)
    dynamic_set = _scenarios(args.dynamic_scenarios, 'dynamic_dev', args.limit)
    chosen = [s.strip() for s in args.strategies.split(',') if s.strip()]
    unknown = sorted(set(chosen) - set(strategies()))
    if unknown or not chosen:
        raise ValueError(f'unknown strategies {unknown}; choose from {", ".join(strategies())}')
    if not get_backend(resolve_backend(args.backend)[0]).generative:
        chosen = chosen[:1]
    rows: Dict[str, Dict[str, Any]] = {}
    open_loop: Dict[str, float] = {}
    for strategy in chosen:
        args.strategy = strategy
        planner, summarizer = _planner_and_summarizer(args)
        single = run_single(single_set, planner, preference=args.preference,
                            summarizer=summarizer, progress=not args.no_progress)
        dynamic = run_dynamic(dynamic_set, planner, seed=args.seed, preference=args.preference,
                              summarizer=summarizer, progress=not args.no_progress)
        by_kind = dynamic['aggregated']['by_kind']
        label = _label(args)
        rows[label] = {
            'strategy': strategy if get_backend(args.backend).generative else 'offline',
            'single': single['aggregated']['accuracy'],
            'conflicting': by_kind.get('conflicting', {}).get('accuracy'),
            'refinement': by_kind.get('refinement', {}).get('accuracy'),
            'dynamic': dynamic['aggregated']['accuracy'],
            'single_per_scenario': single['per_scenario'],
            'dynamic_per_scenario': dynamic['per_scenario'],
        }
        for kind in ('conflicting', 'refinement'):
            open_loop[kind] = by_kind.get(kind, {}).get('open_loop_accuracy')
    table = [['open loop (first plan kept)', None, open_loop.get('conflicting'),
              open_loop.get('refinement'), None, PAPER_OPEN_LOOP[0], PAPER_OPEN_LOOP[1]]]
    for label, row in rows.items():
        paper = (strategy_template(row['strategy']).paper
                 if row['strategy'] in strategies() else {})
        table.append([label, row['single'], row['conflicting'], row['refinement'],
                      paper.get('single'), paper.get('conflicting'), paper.get('refined')])
    markdown = (f'Placement accuracy by prompting strategy ({args.backend}); single: '
                f'{len(single_set)} scenarios, {args.preference} preference; dynamic: '
                f'{len(dynamic_set)} scenarios, seed {args.seed}. Paper: gemini-1.0-pro.\n\n')
    markdown += markdown_table(['method', 'single', 'conflicting', 'refined', 'paper single',
                                'paper conflicting', 'paper refined'], table)
    chart = {label: {'single': row['single'] or 0.0, 'conflicting': row['conflicting'] or 0.0,
                     'refined': row['refinement'] or 0.0} for label, row in rows.items()}
    results = {'aggregated': {label: {k: v for k, v in row.items()
                                      if not k.endswith('per_scenario')}
                              for label, row in rows.items()},
               'open_loop': open_loop, 'per_strategy': rows}
    return _finish(args, 'compare', results, markdown, chart, f'strategies: {args.backend}')


def _finish(args: argparse.Namespace, command: str, results: Dict[str, Any], markdown: str,
            chart: Dict[str, Dict[str, float]], title: str) -> Dict[str, Any]:
    config = {k: v for k, v in vars(args).items() if k not in ('func',)}
    results = {'command': command, 'config': config, **results}
    out = args.out or _default_out(command)
    paths = write_report(out, results, markdown, chart, title)
    print(markdown, end='')
    print(f'\nwrote {paths["results"]}')
    return results


COMMANDS = {'single': cmd_single, 'dynamic': cmd_dynamic, 'gate': cmd_gate,
            'replay': cmd_replay, 'compare': cmd_compare}


def main(argv: Optional[Sequence[str]] = None) -> int:
    """Run `planner-eval`; return the exit status (0 ok, 2 bad input, 3 LLM failure)."""
    args = build_parser().parse_args(list(argv) if argv is not None else None)
    logging.basicConfig(level=logging.DEBUG if args.verbose else logging.WARNING,
                        format='%(levelname)s %(name)s: %(message)s')
    try:
        COMMANDS[args.command](args)
    except (DataError, ValueError) as exc:
        print(f'planner-eval {args.command}: {exc}', file=sys.stderr)
        return 2
    except LLMError as exc:
        print(f'planner-eval {args.command}: {exc}', file=sys.stderr)
        return 3
    return 0


if __name__ == '__main__':
    sys.exit(main())
