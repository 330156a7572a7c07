"""stewart_designer: the Stewart Designer core for Python (docs/python.md).

    import stewart_designer as sd
    design = sd.Design.load("resources/designs/tabletop-sos.stewart.json")
    design["base_radius"] = 0.3                      # a row of the parameter table, SI units
    sd.analyze(design).condition_number_frobenius    # the keys of `stewart-cli analyze --json`
    m = sd.map(design, x=("x", -0.05, 0.05, 101), y=("y", -0.05, 0.05, 101))
    m.values                                         # 101 × 101 float64, a view of the core's grid

Every function computes with the C++ core (the same code as stewart-cli and the GUI) with the GIL released;
results carry the CLI's JSON keys (Result: `r["key"]` as JSON, `r.key` as NumPy arrays). Units are SI: m, rad,
N, s, Hz. Bad input raises DesignError whose `problems` are the (path, message) pairs stewart-cli prints.
Ctrl-C (KeyboardInterrupt) stops map, workspace, dexterity, simulate and optimize within about 0.1 s.
"""

from . import _core
from ._core import CONSTRAINTS, MAP_METRICS, OBJECTIVES, REASON_NAMES, Design, parameter_table
from ._errors import DesignError, Problem
from ._results import MapResult, Result

__version__ = _core.__version__

__all__ = [
    "Design", "DesignError", "Problem", "Result", "MapResult", "MAP_METRICS", "REASON_NAMES",
    "parameter_table", "analyze", "size", "map", "workspace", "dexterity", "fk", "modes", "response",
    "simulate", "tune", "optimize", "choose", "OBJECTIVES", "CONSTRAINTS",
]


def _pose(pose):
    return None if pose is None else [float(v) for v in pose]


def analyze(design: Design, pose=None) -> Result:
    """One pose (default: the home pose) as `stewart-cli analyze --json`: pose [m, rad], leg_lengths [m],
    leg_vectors [m] and unit_vectors (rows = legs), base_joint_angles and platform_joint_angles [rad],
    jacobian and weighted_jacobian (6 × 6), weighting_length [m], det_weighted_jacobian (|det J'|),
    singular_values (of J'), condition_number_2, condition_number_frobenius (None at a singular pose),
    singular, reachable, violations [{leg, limit, joint, value, bound, excess}].
    pose: six numbers x, y, z [m], rx, ry, rz [rad]."""
    return Result(_core._analyze(design, _pose(pose)))


def size(design: Design, pose=None) -> Result:
    """Actuator sizing at a pose (default home) as `stewart-cli size --json`: net_force_peak [N],
    net_torque_peak [N m], torque_to_force_ratio [m], actuator_force_peak {box and ball models [N]},
    platform_radius_for_torque [m], leg_stroke [m], leg_speed_peak [m/s]."""
    return Result(_core._size(design, _pose(pose)))


def map(design: Design, x, y, metric: str = "inverse_condition_number_frobenius", pose=None,
        threads: int = 0, progress=None) -> MapResult:
    """A metric on a 2D grid, as `stewart-cli map --json`.

    x, y: (AXIS, MIN, MAX, N): a pose coordinate x y z [m] or rx ry rz [rad], or a design parameter name
    (SI units); N from 1 to 2048 values, MIN and MAX included. metric: one of MAP_METRICS. pose: the fixed
    coordinates (six numbers [m, rad]); None = each cell at its design's home pose. threads: workers (0 = all
    cores). progress: called with the fraction done (0..1) about every 20 ms from the calling thread; an
    exception it raises cancels the map. Returns a MapResult: values (rows = y) float64 without a copy,
    reasons (primary reason codes, uint8) and REASON_NAMES, x, y, reachable_cells, reason_counts, complete.
    """
    return MapResult(_core._map(design, tuple(x), tuple(y), metric, _pose(pose), int(threads), progress))


def workspace(design: Design, kind: str = "position", pose=None, tolerance: float = 0.01, seed: int = 1,
              max_samples=None, threads: int = 0) -> Result:
    """The reachable workspace's volume, as `stewart-cli workspace --json`: kind (position, orientation or
    full), pose, volume [m³, rad³ or m³ rad³], volume_unit, volume_error, extent, bounding_box, sampling_box,
    singular_fraction, samples, reachable_samples, ..., converged, cancelled. tolerance: target relative
    standard error; seed: of the quasi-random replicas; max_samples: cap (default the core's); threads: 0 =
    all cores."""
    return Result(_core._workspace(design, kind, _pose(pose), float(tolerance), int(seed), max_samples,
                                   int(threads)))


def dexterity(design: Design, region, pose=None, kappa: str = "frobenius", gci_over: str = "region",
              tolerance: float = 0.01, seed: int = 1, max_samples=None, threads: int = 0) -> Result:
    """Dexterity index and global conditioning index over V* = pose ± region, as `stewart-cli dexterity
    --json`. region: six half-ranges dx, dy, dz [m], drx, dry, drz [rad]; kappa: frobenius or 2; gci_over:
    region or workspace."""
    return Result(_core._dexterity(design, [float(v) for v in region], _pose(pose), kappa, gci_over,
                                   float(tolerance), int(seed), max_samples, int(threads)))


def fk(design: Design, lengths, guess=None, all: bool = False) -> Result:
    """Forward kinematics from six leg lengths [m], as `stewart-cli fk --json`: tracking Newton from `guess`
    (default the home pose), or every real assembly mode with all=True (solutions, complex_count,
    at_infinity_count, failed_path_count, path_count, method, status)."""
    return Result(_core._fk(design, [float(v) for v in lengths], _pose(guess), bool(all)))


def modes(design: Design, pose=None) -> Result:
    """Open-loop modes and closed-loop poles at a pose, as `stewart-cli modes --json`: frequencies [Hz],
    damping_ratios, mode_shapes (rows = modes), mass_matrix, stiffness_matrix, geometric_stiffness,
    damping_matrix (SI), closed_loop_poles [{frequency [Hz], damping_ratio}]."""
    return Result(_core._modes(design, _pose(pose)))


def response(design: Design, kind: str = "reference", from_hz: float = 1.0, to_hz: float = 1e4,
             points: int = 500, pose=None) -> Result:
    """Frequency response of the linearised closed loop, as `stewart-cli response --json`: kind (reference,
    transmissibility, compliance), frequency [Hz] (log-spaced), magnitude and phase [rad] (points × 6),
    full_magnitude (points × 6 × 6), bandwidth [Hz] per axis, bandwidth_requirement [Hz],
    meets_bandwidth_requirement."""
    return Result(_core._response(design, kind, float(from_hz), float(to_hz), int(points), _pose(pose)))


def simulate(design: Design, reference: str, duration: float = 0.05, output_rate: float = 10000.0,
             seed: int = 1, pose=None, progress=None) -> Result:
    """The nonlinear simulated run under the leg PID, as `stewart-cli simulate --json`.

    reference: step:AXIS:AMPLITUDE[:START], sine:AXIS:AMPLITUDE:FREQUENCY, chirp:..., or a CSV file (as
    --reference); duration [s]; output_rate [Hz]; seed: sensor noise. Returns time [s] (n), pose and
    pose_reference (n × 6) [m, rad], leg_lengths, leg_length_errors [m] and actuator_forces [N] (n × 6),
    saturated (n × 6 bool), summary {rise_time [s], settling_time [s], overshoot, ...}, status, message,
    stop_time [s], integration_step [s]. progress: called with the fraction done; Ctrl-C cancels."""
    return Result(_core._simulate(design, reference, float(duration), float(output_rate), int(seed),
                                  _pose(pose), progress))


def tune(design: Design, bandwidth=None) -> Result:
    """PID gains for a target bandwidth [Hz] (default the design's requirements.bandwidth), as
    `stewart-cli tune --json`: target_bandwidth [Hz], kp [N/m], ki [N/(m s)], kd [N s/m], linear_bandwidth
    [Hz], minimum_damping_ratio, damping_margin, limited_by_damping, simulated_amplitude_ratio,
    simulation_meets_target, note."""
    return Result(_core._tune(design, None if bandwidth is None else float(bandwidth)))


def optimize(design: Design, vary, objectives, constraints=(), budget: float = 20.0, evaluations: int = 20000,
             seed: int = 1, symmetric: bool = False, progress=None) -> Result:
    """Optimise the geometry (NLopt GN_ISRES then COBYLA/BOBYQA), as `stewart-cli optimize --json`.

    vary: parameter names or (name, min, max) [SI] (joint coordinates of a general design too);
    objectives: names of OBJECTIVES or (name, weight); constraints: names of CONSTRAINTS or (name, value)
    (travel margin, joint spacing [m], lowest-mode multiple); budget: wall-clock seconds (0 = none);
    evaluations: evaluation budget (0 = none); symmetric: keep the three-fold symmetry of varied joints.
    Returns variables, objectives, initial_score, score, constraints, feasible, ..., evaluations, and
    `design`: the best Design found (save it with .save). progress: fraction of the budget used; Ctrl-C
    stops with the best so far raised as KeyboardInterrupt."""
    json = _core._optimize(design, list(vary), list(objectives), list(constraints), float(budget),
                           int(evaluations), int(seed), bool(symmetric), progress)
    best = json.pop("design")
    result = Result(json)
    object.__setattr__(result, "design", best)
    return result


def choose(design: Design, catalogue=(), kind=None, choose=None, joint_angle_workspace=None) -> Result:
    """The verdict of every catalogue entry on the design, as `stewart-cli choose --json`: design, figures
    {force_box, force_ball [N], stroke [m], speed [m/s], bandwidth [Hz], joint_angle [rad], ..., lowest_mode
    [Hz]}, chosen, changes, entries [{kind, id, name, ..., verdict, reasons [...], info}], catalogue_errors.

    catalogue: extra catalogue folders after the shipped one and the user's (as --catalogue); kind:
    actuators, sensors, joints or materials; choose: an entry id written into the design (the result's
    `design` then holds it; save it with .save); joint_angle_workspace: position, orientation or full (θ_req
    over that reachable workspace instead of the travel box)."""
    folders = catalogue if isinstance(catalogue, str) else ":".join(str(c) for c in catalogue)
    json = _core._choose(design, folders, kind, choose, joint_angle_workspace)
    best = json.pop("chosen_design")
    result = Result(json)
    object.__setattr__(result, "chosen_design", best)
    return result
