"""Tests of the Python package rheodem (docs/python.md), run by ctest with /usr/bin/python3 and
PYTHONPATH=BUILD/python (CMakeLists.txt, Python.*). The case is tiny (data/tiny.toml: 100
spheres, about half a second per run); the study has two cases (data/study.toml)."""

import os
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import time
import unittest

import pandas as pd

import rheodem
from rheodem import _rheodem
from rheodem.errors import raise_for

HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.path.join(HERE, "data")
TINY = os.path.join(DATA, "tiny.toml")
TMP = os.environ.get("RHEO_TEST_TMP") or os.path.join(tempfile.gettempdir(), "rheodem-python-tests")


def fresh(name):
    """An empty scratch directory TMP/name (removed first)."""
    d = os.path.join(TMP, name)
    shutil.rmtree(d, ignore_errors=True)
    os.makedirs(d)
    return d


def cli_error(*args):
    """The message `rheodem ARGS` prints after "error: " (its exit code must be 2)."""
    p = subprocess.run([_rheodem.build_exe, *args], capture_output=True, text=True)
    assert p.returncode == 2, (p.returncode, p.stderr)
    lines = p.stderr.rstrip("\n").split("\n")
    at = max(i for i, l in enumerate(lines) if l.startswith("error: "))
    return "\n".join(lines[at:])[len("error: "):]


class CaseTest(unittest.TestCase):
    def test_validate_reports_the_case(self):
        v = rheodem.Case(TINY).validate()
        self.assertEqual(v["particles"], 100)
        self.assertEqual(v["clumps"], 0)
        self.assertEqual(v["program_preset"], "custom")
        self.assertGreater(v["steps"], 0)
        self.assertGreater(v["dt_s"], 0)
        self.assertEqual(v["traverses"], 1)
        self.assertEqual(v["contact"]["cohesion"], "sjkr")
        self.assertGreater(v["memory_bytes"], 0)

    def test_set_is_checked_at_once_and_resolved(self):
        c = rheodem.Case(TINY)
        self.assertIs(c.set("pairs.particle-particle.friction", 0.3), c)
        c.set("run.seed", 7).set("contact.rolling", "epsd2")
        self.assertEqual(c.overrides, ["pairs.particle-particle.friction=0.3", "run.seed=7",
                                       'contact.rolling="epsd2"'])
        r = c.resolved()
        self.assertEqual(r["run"]["seed"], 7)
        self.assertEqual(r["contact"]["rolling"], "epsd2")
        self.assertIn("0.3", str(r["pairs"]))
        with self.assertRaises(rheodem.InputError) as e:
            c.set("pairs.particle-particle.frictoin", 0.3)
        self.assertIn("frictoin", str(e.exception))
        with self.assertRaises(rheodem.InputError):
            c.set("pairs.particle-particle.friction", -1.0)
        with self.assertRaises(rheodem.InputError):
            c.set("pairs.particle-particle.friction", object())
        self.assertEqual(len(c.overrides), 3)  # the failed ones were not kept

    def test_errors_carry_the_command_line_message(self):
        with self.assertRaises(rheodem.InputError) as e:
            rheodem.Case(TINY).set("run.no_such_key", 1)
        self.assertEqual(str(e.exception), cli_error("validate", TINY, "--set", "run.no_such_key=1"))
        self.assertEqual(e.exception.code, 2)
        missing = os.path.join(DATA, "no_such_case.toml")
        with self.assertRaises(rheodem.InputError) as e:
            rheodem.Case(missing)
        self.assertIn(missing, str(e.exception))
        self.assertEqual(str(e.exception), cli_error("validate", missing))

    def test_exit_codes_map_to_exceptions(self):
        for code, cls in ((2, rheodem.InputError), (3, rheodem.NumericalError), (4, rheodem.OutputError),
                          (1, rheodem.RheodemError), (130, KeyboardInterrupt)):
            with self.assertRaises(cls) as e:
                raise_for(code, "message")
            self.assertEqual(str(e.exception), "message")
        raise_for(0, "")
        self.assertTrue(issubclass(rheodem.InputError, rheodem.RheodemError))


class RunTest(unittest.TestCase):
    def test_run_reads_back(self):
        out = os.path.join(fresh("run"), "r1")
        seen = []
        run = rheodem.Case(TINY).run(out, threads=1, quiet=True, progress=seen.append)
        self.assertIsInstance(run, rheodem.RunData)
        self.assertEqual(run.status, "complete")
        self.assertEqual(run.program_preset, "custom")
        self.assertEqual(len(run.traverses), 1)
        t = run.traverses[0]
        self.assertIn("height_mm", t.columns)
        self.assertEqual(t.attrs["units"]["height_mm"], "mm")
        self.assertEqual(t.attrs["units"]["energy_mJ"], "mJ")
        self.assertEqual(t.attrs["tip_speed_mm_per_s"], 300.0)
        self.assertEqual(t.attrs["direction"], "down")
        self.assertAlmostEqual(t["energy_mJ"].iloc[-1], run.summary["traverses"][0]["energy_mJ"], places=3)
        self.assertIsInstance(run.series, pd.DataFrame)
        self.assertIn("time_s", run.series.columns)
        self.assertEqual(run.units["time_s"], "s")
        self.assertEqual(run.units["flow_energy_mJ"], "mJ")
        self.assertEqual(run.flow_energy_mJ, run.summary["flow_energy_mJ"])
        self.assertEqual(len(run.beds), 1)
        bed = rheodem.read_bed(run.beds[0])
        self.assertEqual(len(bed), 100)
        self.assertEqual(bed.attrs["units"]["x"], "m")
        # the same directory again: refused as the command line refuses it, then overwritten
        with self.assertRaises(rheodem.InputError) as e:
            rheodem.Case(TINY).run(out, quiet=True)
        self.assertIn(out, str(e.exception))
        again = rheodem.Case(TINY).run(out, quiet=True, overwrite=True)
        self.assertEqual(again.summary["flow_energy_mJ"], run.summary["flow_energy_mJ"])  # same bits
        self.assertTrue(seen)  # quiet=True: no lines, but the callback runs
        self.assertTrue(all(0.0 <= p["fraction"] <= 1.0 for p in seen))
        self.assertEqual({p["phase"] for p in seen if p["phase_done"]} >= {"settle", "test"}, True, seen)
        self.assertTrue(all(isinstance(p["line"], str) and p["time_s"] >= 0 for p in seen))


class InterruptTest(unittest.TestCase):
    # The test traverse at 0.1 m/s (a third of the case's speed): about a second of wall time, so
    # that progress reports come during it.
    SLOW = ("program.test_tip_speed", 0.1)

    def test_ctrl_c_stops_cleanly_and_resumes(self):
        d = fresh("interrupt")
        c = rheodem.Case(TINY).set(*self.SLOW)

        def ctrl_c_in_the_test(p):  # SIGINT to this process, as Ctrl-C sends it
            if p["phase"] == "test" and not p["phase_done"]:
                os.kill(os.getpid(), signal.SIGINT)

        with self.assertRaises(KeyboardInterrupt) as e:
            c.run(os.path.join(d, "cut"), quiet=True, progress=ctrl_c_in_the_test)
        self.assertIn("rheodem run --resume", str(e.exception))
        cut = rheodem.read_run(os.path.join(d, "cut"))
        self.assertEqual(cut.status, "interrupted")
        self.assertIsNone(cut.summary)
        resumed = rheodem.resume(os.path.join(d, "cut"), quiet=True)
        self.assertEqual(resumed.status, "complete")
        whole = c.run(os.path.join(d, "whole"), quiet=True)
        self.assertEqual(resumed.summary["flow_energy_mJ"], whole.summary["flow_energy_mJ"])  # same bits
        # Python's own SIGINT handler is back after the run
        self.assertIs(signal.getsignal(signal.SIGINT), signal.default_int_handler)

    def test_an_exception_in_the_callback_stops_the_run(self):
        d = fresh("callback")

        class Stop(Exception):
            pass

        def progress(p):
            if p["phase"] == "test":
                raise Stop(p["phase"])

        c = rheodem.Case(TINY).set(*self.SLOW)
        with self.assertRaises(Stop):
            c.run(os.path.join(d, "cut"), quiet=True, progress=progress)
        self.assertEqual(rheodem.read_run(os.path.join(d, "cut")).status, "interrupted")
        self.assertEqual(rheodem.resume(os.path.join(d, "cut"), quiet=True).status, "complete")
        with self.assertRaises(rheodem.InputError):
            c.run(os.path.join(d, "other"), progress=42)


class ReadersTest(unittest.TestCase):
    def test_old_traverse_files_with_comment_lines(self):
        d = fresh("old")
        with open(os.path.join(d, "manifest.json"), "w") as f:
            f.write('{"program": "rheodem", "status": "complete"}\n')
        with open(os.path.join(d, "summary.json"), "w") as f:
            f.write('{"program": "custom", "bfe_mJ": 12.5, "si": null, "traverses": '
                    '[{"index": 1, "kind": "test", "file": "traverse_01.csv", "energy_mJ": 2.0}]}\n')
        with open(os.path.join(d, "traverse_01.csv"), "w") as f:
            f.write("# traverse 1 (test 1): down at tip speed 100 mm/s\n"
                    "# force_N: axial force; energy_gradient_mJ_per_mm = T/(R tan|alpha|) + F (R = 11.7500 mm)\n"
                    "height_mm,time_s,energy_mJ\n5.0,0.0,0.0\n4.0,0.01,2.0\n"
                    "# overload: the force limit was reached at 4.0 mm\n")
        run = rheodem.read_run(d)
        self.assertEqual(run.program_preset, "custom")
        t = run.traverses[0]
        self.assertEqual(list(t.columns), ["height_mm", "time_s", "energy_mJ"])
        self.assertEqual(len(t), 2)
        self.assertEqual(t.attrs["index"], 1)
        self.assertEqual(t.attrs["tip_radius_mm"], 11.75)
        self.assertIn("overload", t.attrs)
        self.assertEqual(run.indices, {"BFE": 12.5, "SI": None})

    def test_new_format_with_sidecars_and_quoted_fields(self):
        d = fresh("new")
        with open(os.path.join(d, "manifest.json"), "w") as f:
            f.write('{"software": "rheodem", "status": "complete"}\n')
        with open(os.path.join(d, "summary.json"), "w") as f:
            f.write('{"program_preset": "svfr", "traverses": [{"index": 1, "file": "traverse_01.csv"}]}\n')
        with open(os.path.join(d, "traverse_01.csv"), "w") as f:
            f.write("height_mm,force_N,kind\n5.0,0.1,\"test, down\"\n")
        with open(os.path.join(d, "traverse_01.json"), "w") as f:
            f.write('{"index": 1, "tip_radius_mm": 11.75, "columns": [{"name": "force_N", "unit": "N", '
                    '"meaning": "axial force"}]}\n')
        with open(os.path.join(d, "bed_settled.csv"), "w") as f:
            f.write("id,x,y,z,radius\n0,0.001,0,0.002,0.001\n")
        with open(os.path.join(d, "bed_settled.json"), "w") as f:
            f.write('{"format": "rheodem bed", "version": 1, "spheres": 1, "clumps": 0, '
                    '"units": {"x": "m", "radius": "m"}}\n')
        run = rheodem.read_run(d)
        self.assertEqual(run.program_preset, "svfr")
        t = run.traverses[0]
        self.assertEqual(t["kind"].iloc[0], "test, down")
        self.assertEqual(t.attrs["tip_radius_mm"], 11.75)
        self.assertEqual(t.attrs["units"]["force_N"], "N")
        bed = rheodem.read_bed(run.beds[0])
        self.assertEqual(bed.attrs["spheres"], 1)
        self.assertEqual(bed.attrs["units"]["radius"], "m")

    def test_ft4_module_tables(self):
        # data/ft4_modules_run: a synthetic run of the three modules written by the C++ writers
        # (tests/support/ft4_module_run.h; Ft4ModuleAnalysis.PythonTestRunDirectoryIsWhatTheWritersWrite
        # keeps it equal to what they write).
        run = rheodem.read_run(os.path.join(DATA, "ft4_modules_run"))
        c = run.compressibility
        self.assertEqual(list(c.columns), ["normal_stress_kPa", "height_mm", "compressibility_pct",
                                           "bulk_density_kg_per_m3", "hold_time_s", "steady"])
        self.assertEqual(len(c), 9)
        self.assertEqual(c["normal_stress_kPa"].iloc[0], 0.5)
        self.assertAlmostEqual(c["compressibility_pct"].iloc[-1], 8.1, places=6)
        self.assertEqual(c["steady"].dtype, bool)
        self.assertEqual(list(c["steady"]), [True] * 8 + [False])
        self.assertEqual(c.attrs["units"]["compressibility_pct"], "%")
        self.assertEqual(c.attrs["units"]["bulk_density_kg_per_m3"], "kg/m^3")
        self.assertAlmostEqual(c.attrs["initial_height_mm"], 20.37, places=9)
        sc = run.shear_cell
        self.assertEqual(list(sc.columns), ["point", "normal_stress_kPa", "shear_stress_kPa",
                                            "pre_shear_shear_stress_kPa"])
        self.assertEqual(list(sc["normal_stress_kPa"]), [7, 6, 5, 4, 3])
        self.assertEqual(sc.attrs["units"]["shear_stress_kPa"], "kPa")
        for key in ("cohesion_kPa", "ffc", "unconfined_yield_strength_kPa", "major_principal_stress_kPa",
                    "angle_internal_friction_deg"):
            self.assertEqual(sc.attrs[key], run.summary[key], key)
        self.assertEqual(sc.attrs["units"]["cohesion_kPa"], "kPa")
        self.assertEqual(sc.attrs["notes"], [])
        tr = run.shear_trace
        self.assertEqual(list(tr.columns), ["time_s", "phase", "step", "normal_stress_Pa", "shear_stress_Pa",
                                            "head_height_mm", "head_angle_deg"])
        self.assertEqual(set(tr["phase"]), {"pre-shear", "shear"})
        self.assertEqual(tr.attrs["units"]["head_angle_deg"], "deg")
        self.assertEqual(tr.attrs["units"]["shear_stress_Pa"], "Pa")
        w = run.wall_friction
        self.assertEqual(list(w["normal_stress_kPa"]), [15, 12, 9, 6, 3])
        self.assertEqual(w.attrs["wall_material"], "steel-304")
        self.assertAlmostEqual(w.attrs["locus_angle_deg"], 18, places=9)
        self.assertAlmostEqual(w["wall_friction_angle_deg"].iloc[-1], run.summary["wall_friction_angle_deg_at_3kPa"],
                               places=6)
        self.assertEqual(len(run.wall_friction_trace), 100)
        self.assertEqual(run.units["compressibility_pct_at_15kPa"], "%")
        self.assertEqual(run.units["wall_friction_angle_deg_at_3kPa"], "deg")
        self.assertEqual(run.units["bulk_density_at_15kPa_kg_per_m3"], "kg/m^3")
        self.assertEqual(run.units["cohesion_kPa"], "kPa")
        # Without the CSVs the tables come from summary.json; a run without the modules has none.
        d = fresh("modules_summary_only")
        for f in ("manifest.json", "summary.json"):
            shutil.copy(os.path.join(DATA, "ft4_modules_run", f), d)
        run2 = rheodem.read_run(d)
        self.assertEqual(list(run2.shear_cell["point"]), [1, 2, 3, 4, 5])
        self.assertEqual(list(run2.shear_cell["shear_stress_kPa"].round(6)), list(sc["shear_stress_kPa"].round(6)))
        self.assertEqual(list(run2.compressibility["steady"]), list(c["steady"]))
        self.assertIsNone(run2.shear_trace)
        self.assertIsNone(run2.wall_friction_trace)
        self.assertEqual(run2.wall_friction.attrs["units"]["wall_friction_angle_deg"], "deg")
        d = fresh("modules_none")
        with open(os.path.join(d, "manifest.json"), "w") as f:
            f.write('{"software": "rheodem", "status": "complete"}\n')
        with open(os.path.join(d, "summary.json"), "w") as f:
            f.write('{"program_preset": "svfr", "traverses": []}\n')
        run3 = rheodem.read_run(d)
        for attr in ("compressibility", "shear_cell", "shear_trace", "wall_friction", "wall_friction_trace"):
            self.assertIsNone(getattr(run3, attr), attr)

    def test_old_bed_file_and_units(self):
        d = fresh("bed")
        p = os.path.join(d, "bed_settled.csv")
        with open(p, "w") as f:
            f.write("# rheodem bed: 2 spheres, 0 clumps, SI units\nid,x,y,z,radius\n0,0,0,0,1e-3\n1,0,0,1,1e-3\n")
        bed = rheodem.read_bed(p)
        self.assertEqual(len(bed), 2)
        self.assertEqual(bed.attrs["spheres"], 2)
        self.assertEqual(bed.attrs["units"]["z"], "m")
        for name, unit in (("energy_gradient_mJ_per_mm", "mJ/mm"), ("torque_mNm", "mN m"), ("blade_Tx_Nm", "N m"),
                           ("cbd_g_per_mL", "g/mL"), ("si", ""), ("time_s", "s"), ("bed_top_m", "m")):
            self.assertEqual(rheodem.unit_of(name), unit, name)

    def test_not_a_run_directory(self):
        with self.assertRaises(rheodem.InputError):
            rheodem.read_run(fresh("empty"))
        with self.assertRaises(rheodem.InputError):
            rheodem.read_study(fresh("empty"))


class StudyTest(unittest.TestCase):
    def test_study_runs_and_analyzes(self):
        out = os.path.join(fresh("study"), "s")
        s = rheodem.Study(os.path.join(DATA, "study.toml")).run(out, jobs=2, quiet=True, analyze=True)
        self.assertIsInstance(s, rheodem.StudyData)
        self.assertEqual(len(s.results), 2)
        self.assertEqual(sorted(s.results["mu_blade"]), [0.1, 0.5])
        self.assertTrue((s.results["status"] == "complete").all())
        self.assertEqual(s.units["flow_energy_mJ"], "mJ")
        self.assertEqual(len(s.cases), 2)
        one = s.run(s.cases[0])
        self.assertEqual(one.status, "complete")
        self.assertIsNotNone(s.point_stats)
        self.assertIn("point_stats", s.analysis)
        with self.assertRaises(rheodem.InputError) as e:  # the directory holds the study already
            rheodem.Study(os.path.join(DATA, "study.toml")).run(out, quiet=True)
        self.assertIn(out, str(e.exception))
        with self.assertRaises(rheodem.InputError):
            rheodem.Study(os.path.join(DATA, "no_such_study.toml"))


    def test_ctrl_c_stops_the_study_and_resume_finishes_it(self):
        out = os.path.join(fresh("study-cut"), "s")
        first = os.path.join(out, "cases", "p0000_r00", "manifest.json")
        done = threading.Event()

        def ctrl_c_once_a_case_runs():
            while not done.is_set() and not os.path.exists(first):
                time.sleep(0.005)
            if not done.is_set():
                os.kill(os.getpid(), signal.SIGINT)

        watcher = threading.Thread(target=ctrl_c_once_a_case_runs)
        watcher.start()
        try:
            with self.assertRaises(KeyboardInterrupt):
                rheodem.Study(os.path.join(DATA, "study.toml")).run(out, jobs=1, quiet=True)
        finally:
            done.set()
            watcher.join()
        s = rheodem.Study(os.path.join(DATA, "study.toml")).run(out, resume=True, quiet=True)
        self.assertEqual(len(s.results), 2)
        self.assertTrue((s.results["status"] == "complete").all())


class FiveLinesTest(unittest.TestCase):
    def test_from_import_to_a_dataframe_in_five_lines(self):
        out = os.path.join(fresh("five"), "study")
        # the five lines of docs/python.md "A study in five lines"
        import rheodem
        study = rheodem.Study(os.path.join(DATA, "study.toml"))
        study.run(out, jobs=2)
        df = rheodem.read_study(out).results
        self.assertIsInstance(df, pd.DataFrame)
        self.assertEqual(len(df), 2)
        self.assertIn("flow_energy_mJ", df.columns)


if __name__ == "__main__":
    unittest.main()


class CalibrateTest(unittest.TestCase):
    def test_calibrate_returns_the_posterior(self):
        out = os.path.join(fresh("calibrate"), "c")
        c = rheodem.calibrate(os.path.join(DATA, "calibration.toml"), out, jobs=2)
        self.assertIsInstance(c, rheodem.CalibrationData)
        self.assertEqual(c.json["simulations"], 6)
        self.assertEqual(list(c.parameters.index), ["mu_blade"])
        p = c.parameters.loc["mu_blade"]
        self.assertTrue(0.1 <= p["q05"] <= p["q50"] <= p["q95"] <= 0.6)
        self.assertEqual(list(c.posterior.columns), ["chain", "draw", "mu_blade", "log_posterior"])
        self.assertGreater(len(c.posterior), 1000)
        self.assertAlmostEqual(c.correlation.loc["mu_blade", "mu_blade"], 1.0)
        self.assertEqual(list(c.targets["response"]), ["flow_energy_mJ"])
        self.assertFalse(pd.isna(c.targets["simulated_mean"][0]))
        self.assertTrue(os.path.isfile(c.best_case))
        import tomllib
        with open(c.best_case, "rb") as f:
            self.assertEqual(tomllib.load(f)["pairs"]["particle-blade"]["friction"], p["map"])
        rheodem.Case(c.best_case).validate()  # a valid case
        again = rheodem.read_calibration(out)
        self.assertTrue(again.posterior.equals(c.posterior))
        with self.assertRaises(rheodem.InputError) as e:  # the directory holds the calibration
            rheodem.calibrate(os.path.join(DATA, "calibration.toml"), out)
        self.assertIn("--resume", str(e.exception))
        same = rheodem.calibrate(os.path.join(DATA, "calibration.toml"), out, resume=True)
        self.assertTrue(same.posterior.equals(c.posterior))
        # --shard passed through: shard 0 of 2 alone takes shard 1 over at once, the same samples.
        sharded = rheodem.calibrate(os.path.join(DATA, "calibration.toml"), os.path.join(fresh("calibrate-shard"), "s"),
                                    jobs=2, shard=(0, 2), shard_takeover=0)
        self.assertTrue(sharded.posterior.equals(c.posterior))
        for bad in ((2, 2), "x", (0, 2, 1)):
            with self.assertRaises(rheodem.InputError):
                rheodem.calibrate(os.path.join(DATA, "calibration.toml"), os.path.join(fresh("calibrate-bad"), "b"),
                                  shard=bad)
        with self.assertRaises(rheodem.InputError):
            rheodem.calibrate(os.path.join(DATA, "calibration.toml"), os.path.join(fresh("calibrate-bad"), "b"),
                              shard_wait=-1)
        with self.assertRaises(rheodem.InputError):
            rheodem.read_calibration(fresh("calibrate-none"))
        script = os.path.join(HERE, "..", "..", "scripts", "calibration_figures.py")
        p = subprocess.run([sys.executable, script, out], capture_output=True, text=True)
        self.assertEqual(p.returncode, 0, p.stderr)
        for name in ("posterior_pairs", "targets"):
            for ext in ("png", "svg"):
                self.assertTrue(os.path.isfile(os.path.join(out, "figures", f"{name}.{ext}")), name)
