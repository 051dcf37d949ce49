"""FMU validation: ``fmpy.validation.validate_fmu`` and ``fmutool -input X.fmu -check``.

``fmutool -check`` (fmu-manipulation-toolbox 2.0) validates ``modelDescription.xml`` against
the FMI XSD and checks the semantic rules the schema cannot express. It logs
``LEVEL | message`` lines on stdout (coloured) and exits with 7 (``CHECK_FAILED``) when a
check logged an error. The verdict here is: exit code 0, no ``ERROR``/``CRITICAL`` line and
the line ``This FMU seems to be compliant with FMI-x``.
"""

from __future__ import annotations

import re
import subprocess
import sys
from dataclasses import dataclass, field
from pathlib import Path

_ANSI = re.compile(r"\x1b\[[0-9;]*[A-Za-z]")
_LINE = re.compile(r"^(DEBUG|INFO|WARNING|ERROR|CRITICAL)\s*\|\s?(.*)$")
_FMUTOOL = "from fmu_manipulation_toolbox.cli.fmutool import fmutool; fmutool()"


@dataclass
class CheckReport:
    """Outcome of one validation tool on one FMU."""

    tool: str
    fmu: Path
    ok: bool
    errors: list[str] = field(default_factory=list)
    warnings: list[str] = field(default_factory=list)
    output: str = ""
    returncode: int = 0
    compliant_with: str | None = None

    def summary(self) -> str:
        """One line verdict plus the errors, for messages and the CLI."""
        head = f"{self.tool}: {self.fmu.name}: {'OK' if self.ok else 'FAILED'}"
        if self.compliant_with:
            head += f" (compliant with FMI-{self.compliant_with})"
        lines = [head] + [f"  error: {e}" for e in self.errors]
        lines += [f"  warning: {w}" for w in self.warnings]
        if not self.ok and not self.errors:
            lines.append(f"  exit code {self.returncode}; output:\n{self.output}")
        return "\n".join(lines)


def validate_fmpy(fmu: str | Path) -> CheckReport:
    """``fmpy.validation.validate_fmu``: a list of problems, empty when valid."""
    from fmpy.validation import validate_fmu

    path = Path(fmu)
    problems = [str(p) for p in validate_fmu(str(path))]
    return CheckReport(
        "fmpy.validate_fmu", path, not problems, problems, output="\n".join(problems)
    )


def parse_fmutool_output(text: str) -> tuple[list[str], list[str], str | None]:
    """``(errors, warnings, compliant FMI version)`` from ``fmutool -check`` output."""
    errors, warnings = [], []
    compliant = None
    for raw in _ANSI.sub("", text).splitlines():
        m = _LINE.match(raw.strip())
        if not m:
            continue
        level, msg = m.groups()
        if level in ("ERROR", "CRITICAL"):
            errors.append(msg)
        elif level == "WARNING":
            warnings.append(msg)
        c = re.search(r"compliant with FMI-([0-9]+(?:\.[0-9]+)*)", msg)
        if c and level == "INFO":
            compliant = c.group(1)
    return errors, warnings, compliant


def check_fmutool(fmu: str | Path, timeout: float = 300.0) -> CheckReport:
    """Run ``fmutool -input FMU -check`` in a subprocess and parse its verdict."""
    path = Path(fmu)
    proc = subprocess.run(
        [sys.executable, "-c", _FMUTOOL, "-input", str(path), "-check"],
        capture_output=True,
        text=True,
        timeout=timeout,
        check=False,
    )
    text = proc.stdout + proc.stderr
    errors, warnings, compliant = parse_fmutool_output(text)
    ok = proc.returncode == 0 and not errors and compliant is not None
    return CheckReport(
        "fmutool -check",
        path,
        ok,
        errors,
        warnings,
        _ANSI.sub("", text),
        proc.returncode,
        compliant,
    )


def validate_all(fmu: str | Path) -> list[CheckReport]:
    """Both checks on one FMU."""
    return [validate_fmpy(fmu), check_fmutool(fmu)]
