# Parameters of the planner_pkg nodes, keyed by node name (loaded by bringup, planner-demo and
# launch/household.launch.py). Every parameter is declared in its node with a typed default and
# a description: `ros2 run planner_pkg <node> --help` lists them. The keys are `/**/<node>` so
# the file applies in any namespace (`-r __ns:=/robot1`, the launch file's `namespace`); a file
# of your own keyed by the bare node name reaches the nodes in the root namespace only.
/**/summarizer:
  ros__parameters:
    # Example placements: a path or a name under config/examples/.
    examples_file: living_room
    # Summarise over the receptacles of /scene (waits for the executor).
    use_scene_receptacles: true
    # auto: gemini when GEMINI_API_KEY or GOOGLE_API_KEY is set, else the offline embedding one.
    backend: auto
    model: ''
    scripted_file: ''
    base_url: ''
    api_key_env: OPENAI_API_KEY

/**/semantic_gate:
  ros__parameters:
    # Gate configuration YAML ('' = the calibrated defaults of planner_pkg.gate).
    config_file: ''
    # Requests per rate window (-1 = the gate config's value, 0 = no limit).
    rate_limit: -1
    # Sentence encoder: minilm, mpnet (after `make mpnet`) or a folder
    # ('' = $PLANNER_EMBEDDING_MODEL, else minilm). The thresholds are calibrated for minilm.
    embedding_model: ''
    # Load the models at start-up; requests that arrive meanwhile are held, then decided.
    warm_up: true
    # Requests waiting for a decision at most; one more is answered rejected/overloaded.
    queue_size: 200
    # Seconds a request may wait once the gate is ready; longer: overloaded (0 = no limit).
    max_wait: 5.0
    preference_wait: 10.0
    # submit_request: seconds a new request's call waits for its plan (or a failed status),
    # seconds it waits for its decision, and calls in progress at most (one more: overloaded).
    plan_wait: 90.0
    decision_wait: 120.0
    service_concurrency: 8
    # The preference history (semantic_gate.sqlite3): '' = $PLANNER_STATE_DIR, else
    # ~/.local/share/planner_pkg/<household>; 'none' keeps nothing.
    state_dir: ''
    household: default

/**/replanner:
  ros__parameters:
    backend: auto
    strategy: few_shot
    self_repair: false
    model: ''
    scripted_file: ''
    base_url: ''
    api_key_env: OPENAI_API_KEY
    # Seconds a whole planner call may take, HTTP retries and backoff included; then
    # /planner_status says failed (0 = no limit).
    plan_timeout: 60.0
    # A failed LLM backend (no key, dead server, timeout, bad reply): none = status failed,
    # the last plan stays, the next /preference plans again; offline = plan offline instead.
    fallback: none
    # Encoder of the embedding backend: minilm, mpnet (after `make mpnet`) or a folder
    # ('' = $PLANNER_EMBEDDING_MODEL, else minilm).
    embedding_model: ''
    llm_delay: 0.0
    # Plan revisions (replanner.sqlite3): '' = $PLANNER_STATE_DIR, else
    # ~/.local/share/planner_pkg/<household>; 'none' keeps nothing.
    state_dir: ''
    household: default

/**/executor:
  ros__parameters:
    # pybullet (sim_bridge.World) or fake (in-memory, tests only).
    sim: pybullet
    # A path or a name under config/scenes/.
    scene_file: living_room
    seed: 0
    gui: false
    # internal: the simulated arm in this process; external: any pick_place action server
    # (sim_arm, a real robot). Longest wait for an external goal's result (0 = no limit).
    arm: internal
    goal_timeout: 300.0
    # Longest wait at an action boundary while the replanner plans a newer plan.
    replan_wait: 10.0
    max_retries: 1
    snapshot_dir: ''
    # Folder for final_front.png and final_top.png when the node stops ('' = none).
    final_snapshot_dir: ''
    fake_step_time: 0.05
    # arm:=internal: the world state for RViz, viser and rosbag (docs/INTERFACES.md, "World state"): joint_states
    # and tf Hz, most scene_markers Hz, camera/image Hz (0 = off; benchmarks set 0), the most
    # share of the sim thread rendering may take (a slow renderer lowers the camera rate), the
    # camera's size and vertical field of view, a prefix for every TF frame but world.
    joint_state_rate: 25.0
    marker_rate: 5.0
    camera_rate: 2.0
    camera_budget: 0.1
    camera_width: 320
    camera_height: 240
    camera_fov: 50.0
    frame_prefix: ''
    # Action journal, object poses, plans received (executor.sqlite3): as the replanner's.
    state_dir: ''
    household: default

# The simulated arm as a pick_place action server (executor arm:=external; the launch file's
# sim_arm:=true): the same world parameters as the executor's.
/**/sim_arm:
  ros__parameters:
    sim: pybullet
    scene_file: living_room
    seed: 0
    gui: false
    fake_step_time: 0.05
    publish_clock: true
    # World state for RViz, viser and rosbag (docs/INTERFACES.md, "World state"): joint_states
    # and tf Hz, most scene_markers Hz, camera/image Hz (0 = off; benchmarks set 0), the most
    # share of the sim thread rendering may take (a slow renderer lowers the camera rate), the
    # camera's size and vertical field of view, a prefix for every TF frame but world.
    joint_state_rate: 25.0
    marker_rate: 5.0
    camera_rate: 2.0
    camera_budget: 0.1
    camera_width: 320
    camera_height: 240
    camera_fov: 50.0
    frame_prefix: ''
