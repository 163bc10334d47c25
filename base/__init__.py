"""The bottom layer every part of the project uses; it imports neither YADE nor dolfinx.

``materials`` (material files), ``saturation`` (Eqs 3-4, S_crit, the regime), ``paper`` (Eq. 24,
Table 3), ``dimensionless`` (the inertia number), ``cell_geometry`` (Table 2), ``run_params`` (a
run's parameters), ``steady_state`` (the stopping rule and a run's statistics), ``run_folder``
(a run's files, lock and integrity check), ``provenance`` and ``figures`` (how results are saved).
"""
