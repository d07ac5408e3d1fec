// module.cpp: the extension module rheodem._rheodem (pybind11): python_api.h to Python, the GIL
// released for each call. The package python/rheodem/ turns the returned (code, message, log,
// json) into results and exceptions (docs/python.md).
#include <pybind11/functional.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>

#include "core/stop_flag.h"
#include "python/python_api.h"
#include "run/progress.h"

namespace pyb = pybind11;

namespace {

pyb::tuple outcome(const rheo::py::Outcome& o) {
    return pyb::make_tuple(o.code, o.message, o.log, o.json);
}

pyb::object or_none(double v) { return v < 0 ? pyb::object(pyb::none()) : pyb::object(pyb::float_(v)); }

// A progress report as the dict the package's progress= callbacks get (docs/python.md).
pyb::dict report_dict(const rheo::ProgressReport& r) {
    pyb::dict d;
    d["phase"] = r.phase;
    d["fraction"] = r.phase_fraction;
    d["eta_s"] = or_none(r.phase_eta_s);
    d["eta_bound"] = r.phase_eta_bound;
    d["run_fraction"] = or_none(r.run_fraction);
    d["run_eta_s"] = or_none(r.run_eta_s);
    d["run_eta_bound"] = r.run_eta_bound;
    d["time_s"] = r.time_s;
    d["elapsed_s"] = r.elapsed_s;
    d["steps"] = r.steps;
    d["phase_done"] = r.phase_done;
    d["note"] = r.note;
    d["line"] = rheo::progress_line(r, false);
    return d;
}

}  // namespace

PYBIND11_MODULE(_rheodem, m) {
    m.doc() = "rheodem's C++ core (use the package rheodem, not this module)";
    m.def(
        "validate",
        [](const std::string& case_path, const std::vector<std::string>& overrides, const std::string& from_bed,
           const std::string& max_memory) {
            rheo::py::Outcome o;
            {
                pyb::gil_scoped_release unlocked;
                o = rheo::py::validate(case_path, overrides, from_bed, max_memory);
            }
            return outcome(o);
        },
        pyb::arg("case_path"), pyb::arg("overrides"), pyb::arg("from_bed"), pyb::arg("max_memory"));
    m.def(
        "resolved",
        [](const std::string& case_path, const std::vector<std::string>& overrides, const std::string& from_bed) {
            rheo::py::Outcome o;
            {
                pyb::gil_scoped_release unlocked;
                o = rheo::py::resolved(case_path, overrides, from_bed);
            }
            return outcome(o);
        },
        pyb::arg("case_path"), pyb::arg("overrides"), pyb::arg("from_bed"));
    m.def(
        "run",
        [](const std::string& case_path, const std::string& out_dir, const std::vector<std::string>& overrides,
           int threads, bool quiet, const std::string& from_bed, const std::string& resume_dir, bool overwrite,
           const std::string& max_memory, const pyb::object& progress) {
            rheo::RunOptions r;
            r.case_path = case_path;
            r.out_dir = out_dir;
            r.overrides = overrides;
            r.threads = threads;
            r.quiet = quiet;
            r.from_bed = from_bed;
            r.resume_dir = resume_dir;
            r.overwrite = overwrite;
            // The callback runs on this thread between steps, with the GIL taken for it; an
            // exception it raises stops the run (as Ctrl-C does) and is raised again here.
            std::shared_ptr<pyb::error_already_set> raised;
            if (!progress.is_none())
                r.on_progress = [&progress, &raised](const rheo::ProgressReport& rep) {
                    pyb::gil_scoped_acquire locked;
                    if (raised) return;
                    try {
                        progress(report_dict(rep));
                    } catch (pyb::error_already_set& e) {
                        raised = std::make_shared<pyb::error_already_set>(std::move(e));
                        rheo::g_stop_requested.store(true);
                    }
                };
            rheo::py::Outcome o;
            {
                pyb::gil_scoped_release unlocked;
                o = rheo::py::run(r, max_memory);
            }
            if (raised) {
                pyb::error_already_set e = *raised;
                raised.reset();
                throw e;
            }
            return outcome(o);
        },
        pyb::arg("case_path"), pyb::arg("out_dir"), pyb::arg("overrides"), pyb::arg("threads"), pyb::arg("quiet"),
        pyb::arg("from_bed"), pyb::arg("resume_dir"), pyb::arg("overwrite"), pyb::arg("max_memory"),
        pyb::arg("progress"));
    m.def(
        "study",
        [](const std::string& study_file, const std::string& out_dir, int jobs, int threads_per_job, bool resume,
           bool overwrite, bool quiet, const std::string& max_memory, const std::string& exe) {
            rheo::py::StudyCall c;
            c.study_file = study_file;
            c.out_dir = out_dir;
            c.jobs = jobs;
            c.threads_per_job = threads_per_job;
            c.resume = resume;
            c.overwrite = overwrite;
            c.quiet = quiet;
            c.max_memory = max_memory;
            c.exe = exe;
            rheo::py::Outcome o;
            {
                pyb::gil_scoped_release unlocked;
                o = rheo::py::study(c);
            }
            return outcome(o);
        },
        pyb::arg("study_file"), pyb::arg("out_dir"), pyb::arg("jobs"), pyb::arg("threads_per_job"),
        pyb::arg("resume"), pyb::arg("overwrite"), pyb::arg("quiet"), pyb::arg("max_memory"), pyb::arg("exe"));
    m.def(
        "analyze",
        [](const std::string& study_dir, const std::string& model) {
            rheo::py::Outcome o;
            {
                pyb::gil_scoped_release unlocked;
                o = rheo::py::analyze(study_dir, model);
            }
            return outcome(o);
        },
        pyb::arg("study_dir"), pyb::arg("model"));
    m.attr("has_progress") = true;
#ifdef RHEODEM_EXE
    m.attr("build_exe") = RHEODEM_EXE;
#else
    m.attr("build_exe") = "";
#endif
}
