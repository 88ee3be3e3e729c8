name: data_size
title: "Learning curve (ours, issue 23: what more demonstrations buy): the ablation base model on a quarter, a half and all of its train windows"
train_config: driveirl/learning/configs/train_ablation.yaml
suite: scenarios/suites/paper_ablation.yaml
eval_cf: {split: irl-val}
rows:
  - {label: 1/4 of the train windows, train: {max_train_windows: 600}}
  - {label: 1/2, train: {max_train_windows: 1200}}
  - {label: all (Base), train: {}}
notes: >-
  Every row trains with the ablation recipe (train_ablation.yaml: 7 epochs, one cosine cycle, at
  most 2,000 evenly spaced windows per source of the Strip SUMO-expert recordings and the NGSIM
  pairs) and differs only in how many of those train windows it keeps (evenly spaced, of about
  2,400); the validation windows, and so the val NLL, are the same for every row. eval-cf: the
  NGSIM pairs of the validation split. A curve that still falls at "all" says more data would
  help; its slope says how much.
