<?xml version="1.0"?>
<package format="2">
  <name>mapnbv_evaluation</name>
  <version>0.1.0</version>
  <description>
    Evaluation report for MAP-NBV benchmarks: make_report.py reads a results folder written by
    the batch evaluator (rounds.csv, runs.csv, optional experiment.yaml) and writes REPORT.md with
    PNG figures: a summary per strategy and team size, the Table I analogue (points seen,
    MAP-NBV vs frontier), the Fig. 6 analogue (team CD-l2 and coverage per iteration), runtime,
    distance flown, and a side-by-side with the paper's headline numbers.
  </description>
  <maintainer email="maintainers@users.noreply.example">MAP-NBV maintainers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <test_depend>python3-numpy</test_depend>
  <test_depend>python3-matplotlib</test_depend>
</package>
