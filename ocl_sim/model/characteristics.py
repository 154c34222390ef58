"""Wave-propagation characteristics of a catenary (``002_…`` §3.1.3–3.1.5, IEC 60913 5.2.4).

Plain functions of tensions, masses per length and speed; ``ocl compile`` prints them per wire.
"""

import math
from dataclasses import dataclass

#: km/h → m/s.
KMH_TO_M_S = 1.0 / 3.6
#: Speeds above this fraction of the contact wire's wave speed deteriorate the contact quality
#: (``002_…`` §3.1.3, citing the TSI).
RECOMMENDED_SPEED_FRACTION = 0.7


def wave_speed_m_s(tension_N: float, mass_per_length_kg_m: float) -> float:
    """Transverse wave propagation speed of a tensioned wire, c = √(T/m′) (``002_…`` eq. 3.7).

    Parameters
    ----------
    tension_N
        Wire tension [N].
    mass_per_length_kg_m
        Mass per unit length [kg/m].

    Returns
    -------
    float
        Wave speed [m/s].
    """
    return math.sqrt(tension_N / mass_per_length_kg_m)


def impedance_Ns_m(tension_N: float, mass_per_length_kg_m: float) -> float:
    """Wave impedance of a tensioned wire, Z = √(T·m′) [N·s/m]."""
    return math.sqrt(tension_N * mass_per_length_kg_m)


def doppler_factor(wave_speed: float, speed_m_s: float) -> float:
    """Doppler factor α = (c − v)/(c + v) (``002_…`` eq. 3.11)."""
    return (wave_speed - speed_m_s) / (wave_speed + speed_m_s)


def reflection_coefficient(messenger_impedance_Ns_m: float, contact_impedance_Ns_m: float) -> float:
    """Reflection coefficient at a mass-free dropper r = Z_MW/(Z_MW + Z_CW) (``002_…`` eq 3.10)."""
    return messenger_impedance_Ns_m / (messenger_impedance_Ns_m + contact_impedance_Ns_m)


@dataclass(frozen=True)
class WaveCharacteristics:
    """The wave characteristics of one catenary at one speed."""

    speed_kmh: float
    contact_wave_speed_m_s: float
    messenger_wave_speed_m_s: float
    stitch_wave_speed_m_s: float | None
    speed_ratio: float
    """v / c of the contact wire."""
    doppler: float
    """α = (c − v)/(c + v)."""
    reflection: float
    """r = Z_MW / (Z_MW + Z_CW), Z_CW of all contact wires together."""
    amplification: float
    """γ = r / α (> 1: amplification)."""

    @property
    def above_recommended(self) -> bool:
        """Whether v > 0.7·c of the contact wire."""
        return self.speed_ratio > RECOMMENDED_SPEED_FRACTION


def wave_characteristics(
    contact: tuple[float, float],
    messenger: tuple[float, float],
    speed_kmh: float,
    contact_count: int = 1,
    stitch: tuple[float, float] | None = None,
) -> WaveCharacteristics:
    """Wave speeds, v/c, α, r and γ of a catenary.

    Parameters
    ----------
    contact, messenger, stitch
        ``(tension_N, mass_per_length_kg_m)`` of one contact wire, the messenger, the stitch wire.
    speed_kmh
        Train speed [km/h].
    contact_count
        Parallel contact wires: their impedances add.
    """
    c_cw = wave_speed_m_s(*contact)
    v = speed_kmh * KMH_TO_M_S
    alpha = doppler_factor(c_cw, v)
    r = reflection_coefficient(impedance_Ns_m(*messenger), contact_count * impedance_Ns_m(*contact))
    return WaveCharacteristics(
        speed_kmh=speed_kmh,
        contact_wave_speed_m_s=c_cw,
        messenger_wave_speed_m_s=wave_speed_m_s(*messenger),
        stitch_wave_speed_m_s=wave_speed_m_s(*stitch) if stitch else None,
        speed_ratio=v / c_cw,
        doppler=alpha,
        reflection=r,
        amplification=r / alpha if alpha > 0 else math.inf,
    )


def scenario_wave_characteristics(scenario) -> WaveCharacteristics:
    """:func:`wave_characteristics` of a scenario's catenary wires at its speed.

    Parameters
    ----------
    scenario
        A :class:`~ocl_sim.spec.scenario.Scenario` (the catenary's wire data, the speed).
    """
    wires = scenario.catenary.wires
    return wave_characteristics(
        (wires.contact.tension_N, wires.contact.mass_per_length_kg_m),
        (wires.messenger.tension_N, wires.messenger.mass_per_length_kg_m),
        scenario.operation.speed_kmh,
        contact_count=wires.contact.count,
        stitch=(wires.stitch.tension_N, wires.stitch.mass_per_length_kg_m)
        if wires.stitch
        else None,
    )
