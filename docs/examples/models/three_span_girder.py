"""An OpenSeesPy model of a three-span continuous girder, 3 x 40 m, for `bridge.model = "opensees"`.

wvb runs this file after `ops.wipe()` and then calls `ops.eigen` itself; the deck's spine is
nodes 1 to 49 along the global X axis (`deck_nodes` in the scenario). A prestressed-concrete box
girder of a double-track railway line, idealised as one elastic beam line: the section values
below are round figures of that kind of deck, not those of a particular bridge. Masses are lumped
at the nodes (ballast and track included in the 20 t/m), with the section's polar mass moment for
torsion. Supports: pinned at x = 0 (the fixed bearing), sliding at 40, 80 and 120 m; every
support holds the deck in torsion.
"""

import openseespy.opensees as ops

SPAN, N_SPAN, ELEMENTS_PER_SPAN = 40.0, 3, 16  # m, -, -
E, G = 3.45e10, 1.44e10  # Pa: C50 concrete
AREA, I_VERTICAL, I_LATERAL, J = 7.0, 5.4, 30.0, 10.0  # m^2, m^4
MASS, POLAR_MASS = 2.0e4, 2.6e5  # kg/m, kg m^2/m

n_elem = N_SPAN * ELEMENTS_PER_SPAN
h = SPAN / ELEMENTS_PER_SPAN
ops.model("basic", "-ndm", 3, "-ndf", 6)
for i in range(n_elem + 1):
    share = 0.5 if i in (0, n_elem) else 1.0  # end nodes carry half an element
    ops.node(i + 1, i * h, 0.0, 0.0)
    ops.mass(i + 1, *(share * MASS * h,) * 3, share * POLAR_MASS * h, 0.0, 0.0)
ops.geomTransf("Linear", 1, 0.0, 0.0, 1.0)  # local z up: Iz is the lateral, Iy the vertical inertia
for i in range(n_elem):
    ops.element("elasticBeamColumn", i + 1, i + 1, i + 2, AREA, E, G, J, I_VERTICAL, I_LATERAL, 1)
ops.fix(1, 1, 1, 1, 1, 0, 0)
for k in range(1, N_SPAN + 1):
    ops.fix(1 + k * ELEMENTS_PER_SPAN, 0, 1, 1, 1, 0, 0)
