"""DesignError: the core refused a design, a value or an option (stewart-cli prints the same problems)."""

from typing import NamedTuple


class Problem(NamedTuple):
    """One problem: where (a JSON path, a parameter or option name) and what is wrong, with the value."""

    path: str
    message: str
    file: str = ""
    line: int = 0
    column: int = 0

    def __str__(self) -> str:
        # The core's formatProblem: "file:line:column: message" or "file: path: message".
        if self.file and self.line:
            return f"{self.file}:{self.line}:{self.column}: {self.message}"
        parts = [p for p in (self.file, self.path) if p]
        return ": ".join(parts + [self.message])


class DesignError(ValueError):
    """Raised for a bad design file, parameter value or option; `problems` lists every Problem found."""

    def __init__(self, problems):
        self.problems = [p if isinstance(p, Problem) else Problem(*p) for p in problems]
        super().__init__("\n".join(str(p) for p in self.problems))
