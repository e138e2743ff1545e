# Semantic-gate thresholds (cosines of MiniLM all-MiniLM-L6-v2), fitted on a development pair
# file. Regenerate with:
#   python -m planner_pkg.tools.calibrate_gate --pairs planner_pkg/data/semantic_pairs_dev.yml
#     --out config/gate_calibration.yaml
# (or the console script `planner-gate-calibrate`). Keys under `gate:` are GateConfig fields
# (other keys there survive a re-run); `calibration:` records the fit, ignored when loading.
gate:
  torch_threads: 1
  item_threshold: 0.8
  head_threshold: 0.9
  receptacle_threshold: 0.8
  text_threshold: 0.85
  scene_receptacle_threshold: 0.6
calibration:
  pairs: semantic_pairs_dev.yml
  n_pairs: 40
  dev_accuracy: 1.0
  dev_accuracy_with_priors: 1.0
  grid:
  - 0.6
  - 0.98
  - 0.01
  date: '2026-12-12'
