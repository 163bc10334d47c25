"""Pendular-bridge theory of the paper (Eqs 2-10) and its YADE contact behaviour (Eqs 21-23).

``bridge`` holds the pure theory, ``water_forces`` what one saturation puts on the grains,
``capillary_tables`` the force tables that YADE's capillary engine reads, ``yade_contact`` the
scene set-up (it imports YADE; the other modules do not). The saturation of the cubic cell
(Eqs 3-4), S_crit and the materials are in the bottom package ``base``.
"""
