ugv:
  field_solver: fast
