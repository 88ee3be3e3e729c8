name: history
title: "History ablation (ours, issue 23: inputs that can tell drivers apart): 1 s of ego past, the paper's, against 3 s"
train_config: driveirl/learning/configs/train_ablation.yaml
suite: scenarios/suites/paper_ablation.yaml
eval_cf: {split: irl-val}
rows:
  - {label: Base (ours), train: {}}
  - {label: History 3 s, train: {features: {history_s: 3.0, past_times: [-3.0, -2.8, -2.6, -2.4, -2.2, -2.0, -1.8, -1.6, -1.4, -1.2, -1.0, -0.8, -0.6, -0.4, -0.2]}}}
notes: >-
  Both rows train with the ablation budget (train_ablation.yaml) and differ only in how much of
  the ego's past the features read: MaxJerk's window (history_s) and PastCoupling's past states
  (past_times, every 0.2 s; 15 states from -3.0 s instead of 5 from -1.0 s). The 3 s model's
  planner declares its history (api.history_of), so the harness, eval-cf and the demonstrations
  give it 3 s; its windows start 2 s later in each expert segment. eval-cf: the NGSIM pairs of
  the validation split (held out from training, used for this choice; the test split is the
  issue's target and is not looked at here).
