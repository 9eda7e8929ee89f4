"""Control laws of the open boundaries: the outlet that holds its depth and the inlet that
holds the net discharge (paper Sect. 2, last two paragraphs; issue 23). Units: m, s, kg/m.

Outlet (``outflow[].velocity: hold_depth``). The paper imposes the hydrostatic pressure of
the outlet depth h2 in the outflow buffer and zero-gradient velocity. A buffer that only
copies the velocity of the strip upstream is neutral: any depth passes any discharge, so the
tailwater settles wherever the interior puts it (0.080 m for h2 = 0.056 m on T21). In a
subcritical outflow one characteristic enters the domain from downstream, and the condition it
carries is the depth: the outgoing invariant u + 2 sqrt(g h) is taken from the strip and
h = h2 is imposed, so to first order

    u_b = u_strip + sqrt(g / h2) (h_strip - h2)

(a depth error dh leaves at the discharge sqrt(g h2) dh of a gravity wave of that height; the
gain is the wave's, not a tuned one). The zero-gradient copy u_strip stays, as the paper has
it. A proportional law alone leaves whatever offset the interior's momentum balance asks of
it, so an integral term removes it:

    u_b = u_strip + sqrt(g / h2) (e_f + integral(e dt) / reset_time),   e = h_strip - h_out,

e_f the error low-pass filtered over DEPTH_FILTER_TIME (the measured depth moves in steps as
particles cross the strip's bins), h_out the outlet depth (h2, or the tailgate's), and the
correction held within +-MAX_OFFSET_IN_WAVE_SPEED sqrt(g h2) (the integral stops while held).
The default reset_time, 2 s, is a little longer than a gravity wave's run down T21's reach and
back (2 x 1.2 m / sqrt(g h2) = 3.2 s over both ways, 1.6 s one way): chosen, not tuned.
The depth of the strip is the mean over its dx-wide bins of the top of the water column
(``sph/free_surface.depth_profile``) above the outlet's bed.

Inlet (``inflow[].regulation: net_discharge``). The paper regulates the entering particles
'in time in order to guarantee the exact mass flow rate'. Water flowing back over x_in is
removed (it leaves through the inlet), so a buffer that moves at U_c brings in less than
rho U_c h1 net. The buffer's velocity is raised by the mass still owed,

    U_b = U_c + D / (rho h1 T_reg),  D = rho U_c h1 t - (entered - backflow)   [kg/m],

kept within [0.5, 1.5] U_c: a proportional law on the cumulative deficit, an integral law on
the rate, so the net rate equals rho U_c h1 in the mean with a lag T_reg, and the deficit
left is the backflow of the last T_reg. The depth h1 and the lattice stay as they are.
"""
import math

DEPTH_FILTER_TIME = 0.1          # [s] low-pass filter of the measured outlet depth
MAX_OFFSET_IN_WAVE_SPEED = 0.5   # [-] |u_b - u_strip| <= 0.5 sqrt(g h2)
INLET_RANGE = (0.5, 1.5)         # [-] U_b / U_c


class DepthHold:
    """Proportional-integral law of the outflow buffer's velocity offset [m/s] on the
    outlet depth error (module docstring)."""

    def __init__(self, depth: float, gravity: float, reset_time: float = 2.0):
        self.nominal = depth
        self.gain = math.sqrt(gravity / depth)                 # [1/s]
        self.limit = MAX_OFFSET_IN_WAVE_SPEED * math.sqrt(gravity * depth)   # [m/s]
        self.reset_time = reset_time
        self.filtered_error = None
        self.integral = 0.0                                    # [m s]
        self.depth = float("nan")                              # last measured depth [m]
        self.offset = 0.0                                      # u_b - u_strip [m/s]

    def update(self, measured: float, target: float, dt: float) -> float:
        """New offset u_b - u_strip [m/s] for the measured strip depth and the target outlet
        depth [m] after a step dt [s]; a NaN depth (no water in the strip) keeps the last."""
        self.depth = measured
        if not math.isfinite(measured):
            return self.offset
        error = measured - target
        if self.filtered_error is None:
            self.filtered_error = error
        self.filtered_error += (error - self.filtered_error) * min(1.0, dt / DEPTH_FILTER_TIME)
        integral = self.integral + error * dt
        offset = self.gain * (self.filtered_error + integral / self.reset_time)
        if abs(offset) <= self.limit:
            self.integral = integral
        self.offset = min(max(offset, -self.limit), self.limit)
        return self.offset


def regulated_inflow_velocity(velocity: float, deficit: float, density: float, depth: float,
                              regulation_time: float) -> float:
    """U_b = U_c + D / (rho h1 T_reg) within INLET_RANGE U_c [m/s], for the mass still owed
    D [kg/m] (module docstring)."""
    regulated = velocity + deficit / (density * depth * regulation_time)
    return min(max(regulated, INLET_RANGE[0] * velocity), INLET_RANGE[1] * velocity)
