"""The Modelica side: the library's classes and sources, read without a compiler.

:mod:`~harness.modelica.library` and :mod:`~harness.modelica.userlib` find the
OmniWheels classes and a user's own libraries; :mod:`~harness.modelica.scan`,
:mod:`~harness.modelica.elements` and :mod:`~harness.modelica.index` read
classes, declarations, modifiers and connections from the source text;
:mod:`~harness.modelica.lint` checks the library's rules on them;
:mod:`~harness.modelica.graphics`, :mod:`~harness.modelica.draw` and
:mod:`~harness.modelica.svg` render icons and diagrams; :mod:`~harness.modelica.examples`
knows which signals each example is read by.
"""
