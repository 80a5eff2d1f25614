"""What the results are held against: oracles and checks that know nothing of how a model was simulated.

:mod:`~harness.checks.oracles` (closed forms of the Verification models),
:mod:`~harness.checks.tmeasy` (the paper's tire in Python),
:mod:`~harness.checks.kinematics` (eqs. 8 and 9, any wheel layout, the pose
they integrate to), :mod:`~harness.checks.platforms` (a platform run against
its kinematic reference), :mod:`~harness.checks.regress` (the reference
results), :mod:`~harness.checks.om_check` (every model against OpenModelica)
and :mod:`~harness.checks.compliance` (the Modelica compliance suite).
"""
