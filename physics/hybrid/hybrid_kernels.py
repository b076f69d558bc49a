"""numba kernel of the hybrid system: two PTO/PTI machines and one battery on a DC bus.

Per call (one evaluation of the coupled step):

0. With the command mode ``COMMAND_FRACTION`` (``H_COMMAND_MODE``), each side's command is a
   fraction c in [-1, 1] of the range :func:`command_range` gives at this evaluation's machine
   speed and SOC: command = c x high for c > 0 (motoring), c x (-low) for c < 0 (generating),
   times (1 - 1e-9) so that round-off never reports a curtailment at c = +-1. The command then
   follows the machine's and the battery's limits within a control interval, and a command
   within [-1, 1], either side, alike or mixed, adds no curtailment to what a zero command has
   (which is curtailed only where the hotel share alone exceeds the machine's limit, on the
   ramp of its torque limit at low speed). For forward machine speeds (w >= 0: the plant's
   shafts do not reverse). With ``COMMAND_TORQUE`` (the default) the command is a torque [N m].
1. Each side's torque request is the agent's command plus, with the hotel load supplied through
   the PTOs, a generator torque -P_hotel / (2 eta_gen w_m) (split equally). A side at or below
   its machine's minimum speed (where it can give no torque) gets no hotel share in its request:
   its half of the hotel load is then carried by the battery (the other side's share is not
   raised), and the side reports it with ``FLAG_HOTEL_TO_BATTERY``.
2. The request is clipped to the machine's torque / power / speed limits
   (:mod:`physics.hybrid.machine_kernels`).
3. The bus balance gives the battery terminal power P = P_e,port + P_e,stbd + P_hotel.
4. If P exceeds the discharge limit (power rating, or the SOC ramp near s_min), the motoring
   (PTI) torques are scaled down together until it fits; if the hotel load alone exceeds it, the
   rest is reported as unserved hotel power (auxiliary gensets are not modelled). If -P exceeds
   the charge limit (rating, or the SOC ramp near s_max), the generating (PTO) torques are scaled
   down together.
5. Every curtailment is reported: delivered vs requested torque and a bit-flag per side
   (``FLAG_*`` of the machine kernel, plus the battery and hotel ones here), never silently.

Bus balance (exact up to round-off): P_e,port + P_e,stbd + P_hotel - P_unserved = P_battery.
"""

from __future__ import annotations

from physics._jit import njit
from physics.hybrid import battery_kernels as bk
from physics.hybrid import machine_kernels as mk

__all__ = ["hybrid_derivatives", "command_range", "N_PARAMS", "N_OUTPUTS",
           "COMMAND_TORQUE", "COMMAND_FRACTION",
           "FLAG_DISCHARGE_POWER", "FLAG_SOC_LOW", "FLAG_CHARGE_POWER", "FLAG_SOC_HIGH",
           "FLAG_HOTEL_TO_BATTERY"]

H_MACHINE = 0
"""start of the machine block (``machine_kernels.P_*``, shared by both sides)"""
H_BATTERY = H_MACHINE + mk.N_PARAMS
"""start of the battery block (``battery_kernels.P_*``)"""
H_HOTEL_POWER = H_BATTERY + bk.N_PARAMS
"""hotel load on the bus [W]"""
H_HOTEL_THROUGH_PTO = H_HOTEL_POWER + 1
"""1.0: the machines generate the hotel load; 0.0: the battery supplies it"""
H_COMMAND_MODE = H_HOTEL_THROUGH_PTO + 1
"""what a torque command is: ``COMMAND_TORQUE`` or ``COMMAND_FRACTION``"""
N_PARAMS = H_COMMAND_MODE + 1

COMMAND_TORQUE = 0.0
"""command mode: the command is the machine torque [N m] (PTI > 0, PTO < 0)"""
COMMAND_FRACTION = 1.0
"""command mode: the command is a fraction [-] of :func:`command_range` at each evaluation"""
FRACTION_INSIDE = 1.0 - 1e-9
"""share of the range a command of +-1 gets in ``COMMAND_FRACTION`` mode (round-off margin)"""

FLAG_DISCHARGE_POWER = 8.0
"""PTI curtailed by the battery's discharge power rating"""
FLAG_SOC_LOW = 16.0
"""PTI curtailed because the SOC is at (or within the band of) its lower limit"""
FLAG_CHARGE_POWER = 32.0
"""PTO curtailed by the battery's charge power rating"""
FLAG_SOC_HIGH = 64.0
"""PTO curtailed because the SOC is at (or within the band of) its upper limit"""
FLAG_HOTEL_TO_BATTERY = 128.0
"""hotel load through the PTOs, but this machine is at or below its minimum speed: its half of
the hotel load is not generated here and falls on the battery (not on the other side)"""

# outputs: per side (index + side, side 0 = port, 1 = starboard)
O_TORQUE_REQUEST = 0
"""requested machine torque incl. the hotel share [N m] (2 values)"""
O_TORQUE = 2
"""delivered machine torque [N m] (2 values)"""
O_CURTAILMENT = 4
"""requested minus delivered torque [N m] (2 values)"""
O_FLAGS = 6
"""sum of the active curtailment flags [-] (2 values)"""
O_ELECTRIC_POWER = 8
"""electric power drawn by each machine [W] (2 values; negative = generating)"""
O_BATTERY_POWER = 10
"""battery terminal power, discharge positive [W]"""
O_HOTEL_UNSERVED = 11
"""hotel load the bus could not supply [W]"""
O_DISCHARGE_LIMIT = 12
"""discharge power limit at this SOC [W]"""
O_CHARGE_LIMIT = 13
"""charge power limit at this SOC [W]"""
O_SOC = 14
"""state of charge [-]"""
O_COMMAND = 15
"""commanded machine torque before the hotel share [N m] (2 values): the command itself, or
in ``COMMAND_FRACTION`` mode the torque its fraction of the range is"""
O_BATTERY = 17
"""start of the battery's own outputs (``battery_kernels.O_*``: current, voltages, loss ...)"""
N_OUTPUTS = O_BATTERY + bk.N_OUTPUTS


@njit
def _flag_bit(flags, bit):
    """``flags`` with the bit ``bit`` set (flags are sums of distinct powers of two)."""
    return flags if (int(flags) & int(bit)) else flags + bit


@njit
def _side_torque(mp, w, command, p_hotel, through_pto):
    """One side's request (command + hotel share), its machine-limited torque and flags.

    Returns ``(q_req, q, flags)``: the requested torque [N m], the torque clipped to the
    machine's limits [N m] and the flags [-] (the limit's ``FLAG_*`` when clipped, plus
    ``FLAG_HOTEL_TO_BATTERY`` when this side's hotel share falls on the battery).
    """
    q_req = command
    hotel_to_battery = False
    if through_pto and p_hotel > 0.0:
        if abs(w) > mp[mk.P_MIN_SPEED]:
            q_req -= 0.5 * p_hotel / (mp[mk.P_EFF_GENERATOR] * w)
        else:
            hotel_to_battery = True
    q_lim, lim_flag = mk.machine_torque_limit(mp, w)
    flags = 0.0
    q = q_req
    if q > q_lim:
        q = q_lim
        flags = lim_flag
    elif q < -q_lim:
        q = -q_lim
        flags = lim_flag
    if hotel_to_battery:
        flags += FLAG_HOTEL_TO_BATTERY
    return q_req, q, flags


@njit
def command_range(params, w, soc):
    """(low, high) [N m]: the range of torque commands one machine delivers uncurtailed.

    At speed ``w`` [rad/s] and state of charge ``soc`` [-], with both machines run alike.
    The net machine torque (command plus its hotel share through the PTOs) stays within the
    machine's own limits (torque, power, speed) and within half of what the battery can give
    (motoring: discharge limit less the hotel load on the bus) or take (generating: charge
    limit plus the hotel load), so that both machines at the bound fit the bus balance of
    :func:`hybrid_derivatives` at that speed and SOC. ``low <= 0 <= high``; ``params`` are the
    hybrid parameters (``H_*``).
    """
    mp = params[H_MACHINE:H_MACHINE + mk.N_PARAMS]
    bp = params[H_BATTERY:H_BATTERY + bk.N_PARAMS]
    aw = abs(w)
    p_hotel = params[H_HOTEL_POWER]
    share = 0.0        # generator torque of the hotel share [N m]
    if params[H_HOTEL_THROUGH_PTO] > 0.5 and p_hotel > 0.0 and aw > mp[mk.P_MIN_SPEED]:
        share = 0.5 * p_hotel / (mp[mk.P_EFF_GENERATOR] * aw)
    q_lim, _ = mk.machine_torque_limit(mp, w)
    q_mot = q_lim
    q_gen = q_lim
    if aw > 0.0:
        p_dis, _ = bk.discharge_limit(bp, soc)
        p_ch, _ = bk.charge_limit(bp, soc)
        room_mot = 0.5 * (p_dis - p_hotel) * mp[mk.P_EFF_MOTOR] / aw
        room_gen = 0.5 * (p_ch + p_hotel) / (mp[mk.P_EFF_GENERATOR] * aw)
        q_mot = min(q_mot, max(room_mot, 0.0))
        q_gen = min(q_gen, max(room_gen, 0.0))
    low = min(-q_gen + share, 0.0)
    high = max(q_mot + share, 0.0)
    return low, high


@njit
def hybrid_derivatives(params, battery_state, machine_speed, torque_command, torque_out,  # noqa: C901
                       dstate, out):
    """Delivered machine torques, battery derivatives and the hybrid system's outputs.

    Parameters
    ----------
    params : float64[N_PARAMS]
        Hybrid parameters (``H_*``: machine block, battery block, hotel load).
    battery_state : float64[battery_kernels.N_STATES]
        Battery state (SOC, terminal energy, loss energy).
    machine_speed : float64[2]
        Machine speeds, port and starboard [rad/s].
    torque_command : float64[2]
        Commanded machine torques, port and starboard [N m] (PTI positive, PTO negative), or
        with ``H_COMMAND_MODE`` = ``COMMAND_FRACTION`` fractions [-] of :func:`command_range`
        (see the module docstring).
    torque_out : float64[2]
        Delivered machine torques [N m], written (feed the shaft lines).
    dstate : float64[battery_kernels.N_STATES]
        d(battery state)/dt, written.
    out : float64[N_OUTPUTS]
        Outputs (``O_*``), written.
    """
    mp = params[H_MACHINE:H_MACHINE + mk.N_PARAMS]
    bp = params[H_BATTERY:H_BATTERY + bk.N_PARAMS]
    p_hotel = params[H_HOTEL_POWER]
    through_pto = params[H_HOTEL_THROUGH_PTO] > 0.5
    soc = battery_state[bk.S_SOC]
    fraction = params[H_COMMAND_MODE] == COMMAND_FRACTION
    p_motor = 0.0
    p_gen = 0.0
    for s in range(2):
        w = machine_speed[s]
        command = torque_command[s]
        if fraction:
            low, high = command_range(params, w, soc)
            command *= FRACTION_INSIDE * (high if command > 0.0 else -low)
        out[O_COMMAND + s] = command
        q_req, q, flags = _side_torque(mp, w, command, p_hotel, through_pto)
        torque_out[s] = q
        pe = mk.machine_electric_power(mp, q, w)
        out[O_TORQUE_REQUEST + s] = q_req
        out[O_FLAGS + s] = flags
        out[O_ELECTRIC_POWER + s] = pe
        if pe > 0.0:
            p_motor += pe
        else:
            p_gen += pe
    p_bus = p_motor + p_gen + p_hotel
    p_dis, f_dis = bk.discharge_limit(bp, soc)
    p_ch, f_ch = bk.charge_limit(bp, soc)
    unserved = 0.0
    if p_bus > p_dis:
        rest = p_gen + p_hotel
        k = 0.0
        if p_motor > 0.0:
            k = (p_dis - rest) / p_motor
            k = 0.0 if k < 0.0 else (1.0 if k > 1.0 else k)
            bit = FLAG_SOC_LOW if f_dis < 1.0 else FLAG_DISCHARGE_POWER
            for s in range(2):
                if out[O_ELECTRIC_POWER + s] > 0.0:
                    torque_out[s] *= k
                    out[O_ELECTRIC_POWER + s] *= k
                    out[O_FLAGS + s] = _flag_bit(out[O_FLAGS + s], bit)
        p_bus = rest + k * p_motor
        if p_bus > p_dis:
            unserved = p_bus - p_dis
            p_bus = p_dis
    elif p_bus < -p_ch:
        rest = p_motor + p_hotel
        k = (-p_ch - rest) / p_gen  # p_gen < 0 here: rest >= 0 and p_bus < -p_ch <= 0
        k = 0.0 if k < 0.0 else (1.0 if k > 1.0 else k)
        bit = FLAG_SOC_HIGH if f_ch < 1.0 else FLAG_CHARGE_POWER
        for s in range(2):
            if out[O_ELECTRIC_POWER + s] < 0.0:
                torque_out[s] *= k
                out[O_ELECTRIC_POWER + s] *= k
                out[O_FLAGS + s] = _flag_bit(out[O_FLAGS + s], bit)
        p_bus = rest + k * p_gen
    for s in range(2):
        out[O_TORQUE + s] = torque_out[s]
        out[O_CURTAILMENT + s] = out[O_TORQUE_REQUEST + s] - torque_out[s]
    bo = out[O_BATTERY:O_BATTERY + bk.N_OUTPUTS]
    bk.battery_derivatives(bp, battery_state, p_bus, dstate, bo)
    out[O_BATTERY_POWER] = bo[bk.O_TERMINAL_POWER]
    out[O_HOTEL_UNSERVED] = unserved
    out[O_DISCHARGE_LIMIT] = p_dis
    out[O_CHARGE_LIMIT] = p_ch
    out[O_SOC] = soc
