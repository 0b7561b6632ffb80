# The planner config the report tests' synthetic results were "made with": the paper's rings,
# so their ceilings (view space `paper`) bound map_nbv whatever config/planner.yaml says now.
planner:
  candidates:
    type: paper
