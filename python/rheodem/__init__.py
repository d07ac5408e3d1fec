"""rheodem: the DEM simulator of the Freeman FT4 powder rheometer, from Python (docs/python.md).

    import rheodem
    c = rheodem.Case("case.toml")
    c.set("pairs.particle-particle.friction", 0.3)
    print(c.validate()["particles"])
    run = c.run("out/run1", threads=1, progress=print)
    run.traverses[0].plot(x="height_mm", y="energy_gradient_mJ_per_mm")

    s = rheodem.Study("study.toml").run("out/study1", jobs=2)
    s.results                       # pandas DataFrame, one row per case

    c = rheodem.calibrate("cal.toml", "out/cal1", jobs=2)
    c.parameters[["q05", "q50", "q95"]]   # credible intervals; c.posterior: the samples

The simulation is the C++ core (the extension module rheodem._rheodem over the functions the
command line calls); the readers are pure Python on pandas.
"""

from .errors import InputError, NumericalError, OutputError, RheodemError
from .readers import RunData, StudyData, read_bed, read_csv, read_run, read_study, unit_of
from .runner import Case, Study, analyze, resume, run_study
from .calibration import CalibrationData, calibrate, read_calibration

__all__ = [
    "Case", "Study", "resume", "run_study", "analyze", "calibrate", "read_calibration", "CalibrationData",
    "read_run", "read_study", "read_csv", "read_bed", "unit_of", "RunData", "StudyData",
    "RheodemError", "InputError", "NumericalError", "OutputError",
]
