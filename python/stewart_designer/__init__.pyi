"""Type stubs of stewart_designer (docstrings: the module itself, help(stewart_designer))."""

from typing import Any, Callable, Iterator, Literal, NamedTuple, Optional, Sequence

import numpy as np
import numpy.typing as npt

from ._core import Design as Design

__version__: str

Pose = Sequence[float]  # x, y, z [m], rx, ry, rz [rad]
Progress = Optional[Callable[[float], object]]  # fraction done 0..1

# The parameter table's names (design[name]); help(Design) gives each one's unit and range.
ParameterName = Literal[
    "base_radius",
    "platform_radius",
    "base_half_angle",
    "platform_half_angle",
    "home_height",
    "weighting_length",
    "leg_length_min",
    "leg_length_max",
    "joint_angle_max",
    "leg_diameter",
    "payload_mass",
    "linear_travel_pp",
    "angular_travel_pp",
    "bandwidth",
    "payload_inertia_xx",
    "payload_inertia_yy",
    "payload_inertia_zz",
    "payload_inertia_xy",
    "payload_inertia_xz",
    "payload_inertia_yz",
    "payload_center_of_mass_x",
    "payload_center_of_mass_y",
    "payload_center_of_mass_z",
    "gravity_x",
    "gravity_y",
    "gravity_z",
    "strut_stiffness",
    "strut_damping",
    "strut_force_max",
    "actuator_bandwidth",
    "strut_lower_mass",
    "strut_lower_center_of_mass",
    "strut_lower_inertia",
    "strut_upper_mass",
    "strut_upper_center_of_mass",
    "strut_upper_inertia",
    "sensor_resolution",
    "sensor_noise_rms",
    "control_kind",
    "control_kp",
    "control_ki",
    "control_kd",
    "derivative_filter",
    "sample_rate",
    "delay_samples",
    "gravity_feedforward",
    "base_plate_thickness",
    "base_plate_rim",
    "platform_plate_thickness",
    "platform_plate_rim",
    "platform_plate_density",
]
MetricName = Literal[
    "inverse_condition_number_2",
    "inverse_condition_number_frobenius",
    "det_weighted_jacobian",
    "actuator_force_box",
    "actuator_force_ball",
    "stroke_used",
    "leg_clearance",
]

MAP_METRICS: list[str]
OBJECTIVES: list[str]
CONSTRAINTS: list[str]
REASON_NAMES: dict[int, str]  # reason code -> name; 0 = reachable

class Problem(NamedTuple):
    path: str
    message: str
    file: str = ""
    line: int = 0
    column: int = 0

class DesignError(ValueError):
    problems: list[Problem]
    def __init__(self, problems: Sequence[Problem | tuple]) -> None: ...

class Result:
    """The CLI's JSON keys: r["key"] as JSON, r.key with numeric lists as float64 arrays."""
    @property
    def json(self) -> dict[str, Any]: ...
    def __getitem__(self, key: str) -> Any: ...
    def __getattr__(self, name: str) -> Any: ...
    def __iter__(self) -> Iterator[str]: ...
    def __len__(self) -> int: ...
    def __contains__(self, key: object) -> bool: ...
    def keys(self) -> Any: ...

class MapResult(Result):
    @property
    def values(self) -> npt.NDArray[np.float64]: ...  # rows = y, columns = x; a view of the core's buffer
    @property
    def reasons(self) -> npt.NDArray[np.uint8]: ...  # primary reason code per cell
    @property
    def reason_masks(self) -> npt.NDArray[np.uint8]: ...  # every reason bit per cell (a view)
    @property
    def pose(self) -> Optional[tuple[float, float, float, float, float, float]]: ...
    @property
    def reason_names(self) -> dict[int, str]: ...
    x: Result  # name, unit, minimum, maximum, count, values
    y: Result
    reachable_cells: int
    reason_counts: dict[str, int]
    complete: bool
    def to_json(self) -> dict[str, Any]: ...

def parameter_table() -> list[dict[str, Any]]: ...
def analyze(design: Design, pose: Optional[Pose] = None) -> Result: ...
def size(design: Design, pose: Optional[Pose] = None) -> Result: ...
def map(
    design: Design,
    x: tuple[str, float, float, int],
    y: tuple[str, float, float, int],
    metric: MetricName | str = "inverse_condition_number_frobenius",
    pose: Optional[Pose] = None,
    threads: int = 0,
    progress: Progress = None,
) -> MapResult: ...
def workspace(
    design: Design,
    kind: Literal["position", "orientation", "full"] = "position",
    pose: Optional[Pose] = None,
    tolerance: float = 0.01,
    seed: int = 1,
    max_samples: Optional[int] = None,
    threads: int = 0,
) -> Result: ...
def dexterity(
    design: Design,
    region: Sequence[float],
    pose: Optional[Pose] = None,
    kappa: Literal["frobenius", "2"] = "frobenius",
    gci_over: Literal["region", "workspace"] = "region",
    tolerance: float = 0.01,
    seed: int = 1,
    max_samples: Optional[int] = None,
    threads: int = 0,
) -> Result: ...
def fk(design: Design, lengths: Sequence[float], guess: Optional[Pose] = None, all: bool = False) -> Result: ...
def modes(design: Design, pose: Optional[Pose] = None) -> Result: ...
def response(
    design: Design,
    kind: Literal["reference", "transmissibility", "compliance"] = "reference",
    from_hz: float = 1.0,
    to_hz: float = 1e4,
    points: int = 500,
    pose: Optional[Pose] = None,
) -> Result: ...
def simulate(
    design: Design,
    reference: str,
    duration: float = 0.05,
    output_rate: float = 10000.0,
    seed: int = 1,
    pose: Optional[Pose] = None,
    progress: Progress = None,
) -> Result: ...
def tune(design: Design, bandwidth: Optional[float] = None) -> Result: ...
def optimize(
    design: Design,
    vary: Sequence[str | tuple[str, float, float]],
    objectives: Sequence[str | tuple[str, float]],
    constraints: Sequence[str | tuple[str, float]] = (),
    budget: float = 20.0,
    evaluations: int = 20000,
    seed: int = 1,
    symmetric: bool = False,
    progress: Progress = None,
) -> Result: ...  # .design: the best Design
def choose(
    design: Design,
    catalogue: str | Sequence[str] = (),
    kind: Optional[Literal["actuators", "sensors", "joints", "materials"]] = None,
    choose: Optional[str] = None,
    joint_angle_workspace: Optional[Literal["position", "orientation", "full"]] = None,
) -> Result: ...  # .chosen_design: the Design with the chosen entry
