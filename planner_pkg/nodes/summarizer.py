"""The summarizer node: generalises example placements into the first /preference.

It reads example placements (a file under config/examples/ or an inline list), takes the
receptacles from the file or from /scene, asks the configured backend for a TidyBot-style
summary on a worker thread, and publishes /preference revision 0 (source `summary`) once.
If a newer preference is already on /preference (a late start), it publishes nothing.
"""

from __future__ import annotations

import threading
from typing import Any, List, Optional, Sequence, Tuple

from planner_msgs.msg import Preference as PreferenceMsg
from planner_msgs.msg import Scene as SceneMsg
from rclpy.node import Node

from planner_pkg.core.backends import get_backend, llm_from_settings, resolve_backend
from planner_pkg.core.backends import summarize as summarize_examples
from planner_pkg.core.data import load_examples, parse_inline_examples
from planner_pkg.core.resources import config_path
from planner_pkg.core.types import Placement, Preference
from planner_pkg.nodes.common import STATE_QOS, TOPIC_PREFERENCE, TOPIC_SCENE, run_node
from planner_pkg.nodes.conversions import preference_to_msg
from planner_pkg.nodes.diagnostics import Diagnostics
from planner_pkg.nodes.health import summarizer_parts
from planner_pkg.nodes.parameters import ParamSpec, backend_params, declare_parameters

NODE_NAME = 'summarizer'

PARAMS = [
    ParamSpec('examples_file', 'living_room', 'Example placements: a path, or a name under '
              'config/examples/ of the installed package (ignored when examples is set).'),
    ParamSpec('examples', [], 'Inline example placements, each "object -> receptacle".',
              kind='string_array'),
    ParamSpec('use_scene_receptacles', True, 'Summarise over the receptacles of /scene (wait '
              'for it); false uses the receptacles of the examples file.'),
] + backend_params('Summary')

Summarize = Any  # Callable[[Sequence[Placement], Sequence[str]], str]


def load_example_placements(values: dict) -> Tuple[List[Placement], List[str]]:
    """Return the example placements and the file's receptacles from the parameters."""
    if values['examples']:
        pairs = parse_inline_examples(values['examples'])
        receptacles: List[str] = []
    else:
        data = load_examples(config_path(values['examples_file'], 'examples'))
        pairs, receptacles = data['examples'], data['receptacles']
    examples = [Placement(o, r) for o, r in pairs]
    if not receptacles:
        receptacles = list(dict.fromkeys(p.receptacle for p in examples))
    return examples, receptacles


def build_summarize(values: dict, logger=None) -> Summarize:
    """Return a summarize(examples, receptacles) function for the configured backend."""
    backend, why = resolve_backend(values['backend'])
    if logger is not None:
        logger.info(why)
    llm = llm_from_settings(backend, values) if get_backend(backend).generative else None

    def run(examples: Sequence[Placement], receptacles: Sequence[str]) -> str:
        return summarize_examples(examples, receptacles, backend=backend, llm=llm)
    return run


class SummarizerNode(Node):
    """Publish the summary of the example placements as /preference revision 0."""

    def __init__(self, summarize: Optional[Summarize] = None,
                 examples: Optional[Sequence[Placement]] = None, **node_kwargs: Any) -> None:
        super().__init__(NODE_NAME, **node_kwargs)
        self.params = declare_parameters(self, PARAMS)
        if examples is None:
            self.examples, self.file_receptacles = load_example_placements(self.params)
        else:
            self.examples = list(examples)
            self.file_receptacles = list(dict.fromkeys(p.receptacle for p in self.examples))
        self.summarize = summarize or build_summarize(self.params, self.get_logger())
        self._lock = threading.Lock()
        self._started = False
        self.seen_revision: Optional[int] = None
        self.published: Optional[Preference] = None
        self.last_error = ''
        self.diagnostics = Diagnostics(self, summarizer_parts(self))
        self._pub = self.create_publisher(PreferenceMsg, TOPIC_PREFERENCE, STATE_QOS)
        self.create_subscription(PreferenceMsg, TOPIC_PREFERENCE, self._on_preference,
                                 STATE_QOS)
        self.get_logger().info(f'{len(self.examples)} example placements loaded')
        if self.params['use_scene_receptacles']:
            self.create_subscription(SceneMsg, TOPIC_SCENE, self._on_scene, STATE_QOS)
        else:
            self._start(self.file_receptacles)

    def _on_preference(self, msg: PreferenceMsg) -> None:
        if self.published is None or msg.revision > self.published.revision:
            self.seen_revision = max(self.seen_revision or 0, int(msg.revision))

    def _on_scene(self, msg: SceneMsg) -> None:
        self._start(list(msg.receptacles))

    def _start(self, receptacles: List[str]) -> None:
        with self._lock:
            if self._started:
                return
            self._started = True
        threading.Thread(target=self._summarize, args=(receptacles,), name='summarize',
                         daemon=True).start()

    def _summarize(self, receptacles: List[str]) -> None:
        try:
            text = self.summarize(self.examples, receptacles)
        except Exception as exc:  # noqa: BLE001 - report any backend failure clearly
            self.get_logger().error(f'summary failed: {exc}')
            self.last_error = str(exc)
            return
        if self.seen_revision is not None and self.seen_revision > 0:
            self.get_logger().info(f'preference revision {self.seen_revision} already '
                                   'published; the summary is not needed')
            return
        preference = Preference(text=text, revision=0, source='summary', history=[text],
                                examples=list(self.examples))
        self.published = preference
        if self.context.ok():
            self._pub.publish(preference_to_msg(preference))
        self.get_logger().info(f'preference revision 0: {text!r}')


def main(args=None) -> None:
    """Run the summarizer node until Ctrl-C."""
    run_node(SummarizerNode, args, NODE_NAME, 'summarise example placements into /preference',
             PARAMS)


if __name__ == '__main__':
    main()
