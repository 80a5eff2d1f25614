"""Which signals the demo plots for each example model of the library.

:data:`EXAMPLE_SIGNALS` maps an example's full name to the signals its
``Documentation(info=...)`` says to plot (all names as the FMU result spells
them); :func:`signals_of` falls back to the model's states, at most
:data:`DEFAULT_SIGNALS`, for an example that is not listed.
"""

from __future__ import annotations

from collections.abc import Sequence

__all__ = ["DEFAULT_SIGNALS", "EXAMPLE_SIGNALS", "signals_of"]

# An unlisted example shows this many of its states.
DEFAULT_SIGNALS = 6

_WHEEL_RIG = "OmniWheels.Wheels.Examples."
_TIRE = "OmniWheels.Tires.Examples."

EXAMPLE_SIGNALS: dict[str, tuple[str, ...]] = {
    _TIRE + "CharacteristicCurve": ("s", "F", "slope"),
    _TIRE + "LoadInterpolation": ("Fz", "value", "valueLinear"),
    _TIRE + "TireOnRig": ("sxSet", "tire.fx", "roller.F", "tire.deflectionX.e"),
    _TIRE + "TireLateralSlip": ("sySet", "tire.fy", "tire.fx"),
    _TIRE + "TireSlipStep": ("sxSet", "tire.fx", "tire.deflectionX.e"),
    _TIRE + "TireLiftOff": ("tire.fz", "tire.fx", "tire.fy", "tire.p"),
    _WHEEL_RIG + "CoastingOmniWheel": ("kineticEnergy", "body.v[1]", "body.v[2]", "wheel.omega"),
    _WHEEL_RIG + "CoastingComparison": ("singleRoller.kineticEnergy", "individualRollers.kineticEnergy",
                                        "masslessRollers.kineticEnergy", "singleRoller.body.v[2]",
                                        "individualRollers.body.v[2]", "masslessRollers.body.v[2]"),
    _WHEEL_RIG + "LiftedWheelSpinUp": ("wheel.omega", "drive.tauRef", "wheel.fGround[3]"),
    _WHEEL_RIG + "RegularWheelOnRig": ("wheel.tire.fx", "wheel.tire.fy", "wheel.tire.fz", "drive.tau"),
    _WHEEL_RIG + "SingleRollerWheelOnRig": ("wheel.fFw", "wheel.fR", "wheel.tire.fz", "drive.tau"),
    # Hub force in world axes (fGround[3] is the normal load) and along the roller / rolling axes.
    _WHEEL_RIG + "IndividualRollerWheelOnRig": ("wheel.fGround[1]", "wheel.fGround[2]", "wheel.fGround[3]",
                                                "wheel.fFw", "wheel.fR", "drive.tau"),
    _WHEEL_RIG + "MasslessRollerWheelOnRig": ("wheel.fGround[1]", "wheel.fGround[2]", "wheel.fGround[3]",
                                              "wheel.fFw", "wheel.fR", "drive.tau"),
}
"""Example model -> the signals worth looking at, from its Documentation ("Plot ...")."""


def signals_of(model: str, states: Sequence[str]) -> tuple[str, ...]:
    """The signals to plot for *model*: its EXAMPLE_SIGNALS entry, else its first *states*."""
    return EXAMPLE_SIGNALS.get(model, tuple(states[:DEFAULT_SIGNALS]))
