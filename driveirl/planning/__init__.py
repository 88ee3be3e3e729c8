"""The DriveIRL planning pipeline (paper Sec. 3), one call of ``DriveIRLPlanner.plan`` per replan.

In pipeline order:

1. ``proposals``  the array bundles every stage shares (``ProposalSet``, ``PredictedAgents``);
2. ``generation`` 50-150 trajectory proposals: constant-acceleration profiles along the route,
   Dubins rejoin paths off it;
3. ``prediction`` road users forecast on the proposals' time grid (IDM along lanes, constant
   velocity otherwise, red stop lines as standing boxes);
4. ``near``       the shared geometry pass: the (proposal, time, road user) triples whose boxes
   can reach a window in the ego frame (exact pruning), used by ``ahead`` and ``safety``;
   ``ahead``      the track ahead of each proposal (the lead vehicle's gap), shared by the
   safety filter and the features;
5. ``safety``     the recursive safety filter (follow 1 s, then brake; gap and box checks);
6. ``crosswalk``  yielding to pedestrians on or about to enter a crosswalk the route crosses;
7. ``ttc_check``  the projected time-to-collision check;
8. ``features``   TTC, ACCInfo, MaxJerk, MaxLateralAccel, PastCoupling, SpeedLimit per proposal
   (``ttc_feature`` the TTC's box tests, ``timegrid`` the sampling on the proposals' time grid);
9. ``model``      the scoring network (per-feature LSTMs, self-attention) in torch, for training;
   ``checkpoint`` its file: architecture switches, read as numpy without torch;
   ``scoring``    its numpy inference in the planner (no per-op dispatch, no torch import);
10. ``planner``   ``DriveIRLPlanner``: the stages above, route keeping, the choice, the fallback.

``alloc`` tunes glibc's allocator for the hot path. Imports: the top of ``driveirl`` (``api``,
``geometry``, ``runlog``) only; never ``learning``, ``evaluation``, ``baselines`` or SUMO.
"""
