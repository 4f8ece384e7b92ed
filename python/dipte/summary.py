"""Orbit and atmosphere figures of one orbit, for reports and the command line."""
from __future__ import annotations

from dataclasses import asdict, dataclass

from ._core import DensityProfile, Orbit
from ._export import html_table, number

__all__ = ["orbit_summary", "OrbitSummary"]


@dataclass(frozen=True)
class OrbitSummary:
    """The orbit's figures, in the units their names give.

    Parameters
    ----------
    apogee_altitude_km, perigee_altitude_km, semi_major_axis_km : float
        [km].
    eccentricity : float
        [-].
    period_s : float
        [s].
    apogee_speed_m_s, perigee_speed_m_s : float
        [m/s].
    apogee_density_kg_m3, perigee_density_kg_m3 : float
        [kg/m^3].
    density_ratio_perigee_apogee : float
        [-].
    profile_source : str
        Where the density profile comes from.
    profile_provenance : tuple
        The profile's provenance lines.
    """

    apogee_altitude_km: float
    perigee_altitude_km: float
    semi_major_axis_km: float
    eccentricity: float
    period_s: float
    apogee_speed_m_s: float
    perigee_speed_m_s: float
    apogee_density_kg_m3: float
    perigee_density_kg_m3: float
    density_ratio_perigee_apogee: float
    profile_source: str
    profile_provenance: tuple

    def as_dict(self) -> dict:
        """The summary as a dict.

        Returns
        -------
        dict
            Field name -> value, units in the field names.
        """
        return asdict(self)

    def __repr__(self) -> str:
        return (f"OrbitSummary({self.apogee_altitude_km:g} x {self.perigee_altitude_km:g} km, e = "
                f"{self.eccentricity:.7g}, T = {self.period_s:.7g} s, density {self.apogee_density_kg_m3:.4g} to "
                f"{self.perigee_density_kg_m3:.4g} kg/m^3 (ratio {self.density_ratio_perigee_apogee:.4g}), "
                f"{self.profile_source})")

    def _repr_html_(self) -> str:
        return html_table("OrbitSummary", [(k, number(v)) for k, v in self.as_dict().items() if k != "profile_provenance"])

    def format(self) -> str:
        """The summary as aligned text with units, as `dipte orbit` prints it.

        Returns
        -------
        str
            The text.
        """
        lines = [
            f"orbit               {self.apogee_altitude_km:g} km x {self.perigee_altitude_km:g} km "
            "(apogee x perigee altitude)",
            f"semi-major axis     {self.semi_major_axis_km:.4f} km",
            f"eccentricity        {self.eccentricity:.7f}",
            f"period              {self.period_s:.2f} s ({self.period_s / 60:.2f} min)",
            f"speed               {self.apogee_speed_m_s:.2f} m/s at apogee, "
            f"{self.perigee_speed_m_s:.2f} m/s at perigee",
            f"density             {self.apogee_density_kg_m3:.4e} kg/m^3 at apogee, "
            f"{self.perigee_density_kg_m3:.4e} kg/m^3 at perigee "
            f"(ratio {self.density_ratio_perigee_apogee:.1f})",
            f"density profile     {self.profile_source}",
        ]
        lines += [f"                    {p}" for p in self.profile_provenance if p]
        return "\n".join(lines)


def orbit_summary(orbit: Orbit, profile: DensityProfile) -> OrbitSummary:
    """Figures of `orbit` with densities from `profile` (which must cover the orbit).

    Parameters
    ----------
    orbit : Orbit
        The orbit.
    profile : DensityProfile
        The density profile.

    Returns
    -------
    OrbitSummary
        The orbit's figures.
    """
    profile.require_covers(orbit.perigee_altitude, orbit.apogee_altitude,
                           f"the orbit {orbit.apogee_altitude / 1e3:g} km x "
                           f"{orbit.perigee_altitude / 1e3:g} km")
    apogee, perigee = orbit.state(0.0), orbit.state(orbit.period / 2)
    rho_a = float(profile.density(apogee.altitude))
    rho_p = float(profile.density(perigee.altitude))
    return OrbitSummary(
        apogee_altitude_km=orbit.apogee_altitude / 1e3,
        perigee_altitude_km=orbit.perigee_altitude / 1e3,
        semi_major_axis_km=orbit.semi_major_axis / 1e3,
        eccentricity=orbit.eccentricity,
        period_s=orbit.period,
        apogee_speed_m_s=apogee.speed,
        perigee_speed_m_s=perigee.speed,
        apogee_density_kg_m3=rho_a,
        perigee_density_kg_m3=rho_p,
        density_ratio_perigee_apogee=rho_p / rho_a,
        profile_source=profile.source,
        profile_provenance=tuple(profile.provenance),
    )
