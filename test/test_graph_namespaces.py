"""Two full graphs under /robot1 and /robot2 on one ROS_DOMAIN_ID: no cross-talk.

Eight node processes (executor with the fake world, replanner and summarizer with the
scripted backend, semantic gate), each moved by the standard `-r __ns:=/robotN` as a launch
file's `namespace` does, with its own state folder. A request to /robot1 replans /robot1;
/robot2 keeps its preference, its plan and its world, and nothing appears in the root
namespace. The request is sent by `say --namespace /robot1`, as a user would. Each robot's
diagnostics arrive on its own topic, with its namespace as hardware_id.
"""

from __future__ import annotations

import os
import subprocess
import sys
from typing import Dict, List

from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
import rosenv
from test_graph_loop import (
    OBJECTS,
    RECEPTACLES,
    REQUEST_SHELF,
    TOYS,
    Graph,
    Probe,
    name_list,
    scripted_file,
)
from test_graph_say import say

from planner_pkg.nodes.common import TOPIC_DIAGNOSTICS, event_qos

NAMESPACES = ('/robot1', '/robot2')
DIAGNOSED = ('executor: world', 'replanner: planner', 'semantic_gate: models',
             'summarizer: backend')


class RobotProbe(Probe):
    """A Probe inside one robot's namespace that also records its diagnostics."""

    def __init__(self, context, namespace: str) -> None:
        super().__init__(context, 'probe', namespace=namespace)
        self.diagnostics: List[DiagnosticArray] = []
        self.create_subscription(DiagnosticArray, TOPIC_DIAGNOSTICS, self.diagnostics.append,
                                 event_qos())


class TwoRobots(Graph):
    """Graph, with every process started in a namespace (process key `robotN_<node>`)."""

    def __init__(self, folder: str) -> None:
        super().__init__(folder)
        self.robots: Dict[str, RobotProbe] = {}
        for namespace in NAMESPACES:
            self.robots[namespace] = RobotProbe(self.context, namespace)
            self.executor.add_node(self.robots[namespace])

    def start_in(self, namespace: str, name: str, **params: str) -> None:
        key = f'{namespace.strip("/")}_{name}'
        cmd = [sys.executable, '-m', f'planner_pkg.nodes.{name}', '--ros-args',
               '-r', f'__ns:={namespace}']
        params['state_dir'] = os.path.join(self.folder, namespace.strip('/'), 'state')
        for param, value in params.items():
            cmd += ['-p', f'{param}:={value}']
        log = open(os.path.join(self.folder, f'{key}.log'), 'w', encoding='utf-8')
        self.procs[key] = subprocess.Popen(cmd, env=rosenv.child_env(self.domain),
                                           stdout=log, stderr=subprocess.STDOUT)

    def wait_up(self, *keys: str, timeout: float = 60.0) -> None:
        wanted = {(key.split('_', 1)[1], '/' + key.split('_', 1)[0]) for key in keys}
        self.spin_until(lambda: wanted <= set(self.probe.get_node_names_and_namespaces()),
                        timeout, f'nodes {sorted(wanted)} to appear')

    def start_robot(self, namespace: str, scripted: str) -> None:
        self.start_in(namespace, 'executor', sim='fake', objects=name_list(OBJECTS),
                      receptacles=name_list(RECEPTACLES), fake_step_time='0.05')
        self.start_in(namespace, 'replanner', backend='scripted', scripted_file=scripted,
                      plan_timeout='20.0')
        self.start_in(namespace, 'semantic_gate', rate_limit='0')
        self.start_in(namespace, 'summarizer', backend='scripted', scripted_file=scripted,
                      examples=name_list(['toy train -> storage box', 'pear -> coffee table',
                                          'novel -> shelf']))

    def stop(self):
        for probe in self.robots.values():
            self.executor.remove_node(probe)
            probe.destroy_node()
        return super().stop()


def scene_of(probe: Probe) -> Dict[str, str]:
    msg = probe.log['scene'][-1]
    return dict(zip(msg.objects, msg.object_locations))


def tidied(probe: Probe, toys_to: str) -> bool:
    """Return True when the replanner is idle and every toy rests in `toys_to`."""
    if not (probe.log['status'] and probe.log['scene']):
        return False
    scene = scene_of(probe)
    return (probe.log['status'][-1].state == 'idle' and all(scene.get(o) for o in OBJECTS)
            and all(scene[toy] == toys_to for toy in TOYS))


def gate_ready(probe: RobotProbe) -> bool:
    """Return True once the robot's gate reports its models loaded (level OK)."""
    latest = [s for a in probe.diagnostics for s in a.status if s.name == 'semantic_gate: models']
    return bool(latest) and latest[-1].level == DiagnosticStatus.OK


def test_two_namespaced_graphs_in_one_domain_do_not_cross_talk(tmp_path):
    graph = TwoRobots(str(tmp_path))
    codes = {}
    try:
        scripted = scripted_file(graph.folder)
        for namespace in NAMESPACES:
            graph.start_robot(namespace, scripted)
        one, two = graph.robots['/robot1'], graph.robots['/robot2']
        for probe in (one, two):
            graph.spin_until(lambda p=probe: tidied(p, 'storage box'), 120,
                             f'{probe.get_namespace()} to tidy the toys into the storage box')
        # Two gates load their models at once on a loaded machine: wait for /robot1's to say
        # so on its diagnostics, then `say --namespace` must find that gate and its plan.
        graph.spin_until(lambda: gate_ready(one), 180, 'the /robot1 gate models')
        said = say(graph.domain, '--namespace', '/robot1', '--timeout', '120', REQUEST_SHELF)
        assert said.returncode == 0, said.stdout + said.stderr
        assert 'gate: new' in said.stdout and 'for preference revision 1' in said.stdout
        graph.spin_until(lambda: one.log['plan'] and one.log['plan'][-1].preference_revision
                         == 1 and tidied(one, 'shelf'), 60, '/robot1 to replan and tidy')
        assert [d.decision for d in one.log['gate']] == ['new']
        assert max(p.revision for p in one.log['pref']) == 1
        # /robot2 heard nothing: its preference, plan and world are those of the summary.
        assert two.log['gate'] == []
        assert max(p.revision for p in two.log['pref']) == 0
        assert [(p.revision, p.preference_revision) for p in two.log['plan']] == [(1, 0)]
        assert tidied(two, 'storage box')
        # /action_done is volatile: the probe may have joined after /robot2's steps, so only
        # what it did hear is checked (the latched scene above shows the steps were done).
        assert all(d.plan_revision == 1 for d in two.log['done'])
        # Nothing of either robot in the root namespace.
        assert all(not entries for entries in graph.probe.log.values()), {
            k: len(v) for k, v in graph.probe.log.items()}
        # Each robot's diagnostics on its own topic, named by node, its namespace as hardware.
        for namespace, probe in graph.robots.items():
            graph.spin_until(lambda p=probe: {s.name for a in p.diagnostics for s in a.status}
                             >= set(DIAGNOSED), 30, f'{namespace} diagnostics')
            hardware = {s.hardware_id for a in probe.diagnostics for s in a.status}
            assert hardware == {namespace}
    finally:
        codes = graph.stop()
    assert all(code == 0 for code in codes.values()), f'exit codes {codes}\n{graph.logs()}'
