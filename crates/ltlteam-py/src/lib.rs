//! The native half of the `ltlteam` Python package (`ltlteam._ltlteam`).
//!
//! It is thin on purpose: missions are read, settings checked, plans made,
//! verified and drawn by the same code as the command line
//! ([`ltlteam::session`], [`ltlteam::document`]), and documents cross into
//! Python as the JSON text the command line prints, so `Plan.to_dict()`
//! and `ltlteam plan --json` agree by construction. The public, typed API
//! is the Python package around this module.
//!
//! Long work runs on a thread of its own with a roomy stack (the formula
//! algorithms may recurse as deep as a formula is nested) while the GIL is
//! released; the calling thread wakes every 50 ms to let Python handle
//! signals (Ctrl-C cancels the search and raises `KeyboardInterrupt`) and
//! to call the progress callback.

use ltlteam::automata::{dot, hoa, spin, Buchi, Translator};
use ltlteam::document::{Millionths, PlanDocument, Thousandths, WaypointsDocument};
use ltlteam::env::yaml::{self, Node, Value};
use ltlteam::ltl::{parse_with, Dialect, Store, Syntax};
use ltlteam::plan::{limits::Progress, Outcome, PlanError, Stats};
use ltlteam::session::{self, InputError, LoadedMission};
use ltlteam::settings::{self as table, Caller, Kind, Settings, SETTINGS};
use pyo3::exceptions::{PyRuntimeError, PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::mpsc::{channel, RecvTimeoutError, Sender};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

/// The stack of the threads that do the work.
const STACK_BYTES: usize = 256 << 20;
/// How often the waiting thread looks at signals.
const TICK: Duration = Duration::from_millis(50);
/// How often a plan on the caller's thread looks at signals and progress,
/// at the search's reports: well under PROGRESS_EVERY, so that the
/// callback's calls are not spaced to two looks apart.
const INLINE_TICK: Duration = Duration::from_millis(10);
/// The deepest task planned on the caller's thread (see [`shallow_task`]).
const INLINE_DEPTH: u32 = 64;
/// How often the progress callback is called.
const PROGRESS_EVERY: Duration = Duration::from_millis(100);

/// One of the package's exception classes (`ltlteam._errors`), called with
/// `args`.
fn raise<'py, A: pyo3::call::PyCallArgs<'py>>(py: Python<'py>, class: &str, args: A) -> PyErr {
    let made = py
        .import("ltlteam._errors")
        .and_then(|m| m.getattr(class))
        .and_then(|c| c.call1(args));
    match made {
        Ok(e) => PyErr::from_value(e),
        Err(e) => e,
    }
}

fn mission_error(py: Python<'_>, e: &InputError, path: Option<&str>) -> PyErr {
    raise(
        py,
        "MissionError",
        (
            e.rendered().trim_start_matches("error: "),
            e.message(),
            e.line(),
            e.column(),
            path,
            e.help(),
        ),
    )
}

/// A job for a worker thread.
type Job = Box<dyn FnOnce() + Send>;

/// A thread with a roomy stack that runs jobs one after another. Workers
/// are kept when idle: starting a thread with such a stack costs about
/// 0.1 ms, as much as planning a small mission.
struct Worker {
    jobs: Sender<Job>,
}

/// Idle workers, at most [`MAX_IDLE`].
static IDLE: Mutex<Vec<Worker>> = Mutex::new(Vec::new());
const MAX_IDLE: usize = 64;

impl Worker {
    fn take() -> PyResult<Worker> {
        if let Some(w) = IDLE.lock().ok().and_then(|mut idle| idle.pop()) {
            return Ok(w);
        }
        let (jobs, inbox) = channel::<Job>();
        std::thread::Builder::new()
            .name("ltlteam".into())
            .stack_size(STACK_BYTES)
            .spawn(move || {
                for job in inbox {
                    job();
                }
            })
            .map_err(|e| PyRuntimeError::new_err(format!("cannot start a thread: {e}")))?;
        Ok(Worker { jobs })
    }

    fn give_back(self) {
        if let Ok(mut idle) = IDLE.lock() {
            if idle.len() < MAX_IDLE {
                idle.push(self);
            }
        }
    }
}

/// Runs `work` on a worker thread while the GIL is released. Every [`TICK`]
/// the caller's thread checks for signals and runs `tick`; when either
/// fails, `cancel` (if any) is set, the work is waited for, and the error
/// is returned. A panic in the work is raised again here.
fn run_detached<T, W, K>(
    py: Python<'_>,
    cancel: Option<&AtomicBool>,
    mut tick: K,
    work: W,
) -> PyResult<T>
where
    T: Send + 'static,
    W: FnOnce() -> T + Send + 'static,
    K: FnMut(Python<'_>) -> PyResult<()> + Send,
{
    let worker = Worker::take()?;
    let (done, finished) = channel::<std::thread::Result<T>>();
    let job: Job = Box::new(move || {
        let _ = done.send(std::panic::catch_unwind(std::panic::AssertUnwindSafe(work)));
    });
    worker
        .jobs
        .send(job)
        .map_err(|_| PyRuntimeError::new_err("a worker thread has stopped"))?;
    let tick = &mut tick;
    let outcome = py.detach(move || {
        let mut failure: Option<PyErr> = None;
        loop {
            match finished.recv_timeout(TICK) {
                Ok(result) => return (Some(result), failure),
                Err(RecvTimeoutError::Disconnected) => return (None, failure),
                Err(RecvTimeoutError::Timeout) if failure.is_none() => {
                    let checked = Python::attach(|py| py.check_signals().and_then(|()| tick(py)));
                    if let Err(e) = checked {
                        failure = Some(e);
                        if let Some(c) = cancel {
                            c.store(true, Ordering::Relaxed);
                        }
                    }
                }
                Err(RecvTimeoutError::Timeout) => {}
            }
        }
    });
    match outcome {
        (Some(result), failure) => {
            worker.give_back();
            let value = match result {
                Ok(v) => v,
                Err(panic) => std::panic::resume_unwind(panic),
            };
            match failure {
                Some(e) => Err(e),
                None => Ok(value),
            }
        }
        (None, _) => Err(PyRuntimeError::new_err("a worker thread has stopped")),
    }
}

/// A YAML document as the JSON value it stands for: unquoted scalars that
/// read as numbers, booleans or null become those.
fn yaml_to_json(node: &Node) -> serde_json::Value {
    match &node.value {
        Value::Scalar { text, quoted: true } => serde_json::Value::String(text.clone()),
        Value::Scalar {
            text,
            quoted: false,
        } => match text.as_str() {
            "true" | "True" | "TRUE" => true.into(),
            "false" | "False" | "FALSE" => false.into(),
            "" | "~" | "null" | "Null" | "NULL" => serde_json::Value::Null,
            t => {
                if let Ok(i) = t.parse::<i64>() {
                    i.into()
                } else if let Some(n) = t
                    .parse::<f64>()
                    .ok()
                    .filter(|x| x.is_finite())
                    .and_then(serde_json::Number::from_f64)
                {
                    serde_json::Value::Number(n)
                } else {
                    serde_json::Value::String(t.to_owned())
                }
            }
        },
        Value::Seq(items) => serde_json::Value::Array(items.iter().map(yaml_to_json).collect()),
        Value::Map(entries) => serde_json::Value::Object(
            entries
                .iter()
                .map(|(k, v)| {
                    let key = match &k.value {
                        Value::Scalar { text, .. } => text.clone(),
                        _ => serde_json::to_string(&yaml_to_json(k)).unwrap_or_default(),
                    };
                    (key, yaml_to_json(v))
                })
                .collect(),
        ),
    }
}

/// A checked mission and the text it came from.
#[pyclass(frozen, module = "ltlteam._ltlteam")]
struct NativeMission {
    loaded: Arc<LoadedMission>,
    /// The file it was read from, if any.
    path: Option<String>,
    /// The mission as JSON text, as written (maps still named by path).
    source: String,
}

#[pymethods]
impl NativeMission {
    /// Reads a mission file (YAML or JSON).
    #[staticmethod]
    fn load(py: Python<'_>, path: PathBuf) -> PyResult<NativeMission> {
        let file = path.display().to_string();
        let loaded = py
            .detach(|| session::load_mission(&path))
            .map_err(|e| mission_error(py, &e, Some(&file)))?;
        // The text parsed as a mission, so it parses as YAML.
        let source = yaml::parse(&loaded.text)
            .map(|root| yaml_to_json(&root).to_string())
            .unwrap_or_default();
        Ok(NativeMission {
            loaded: Arc::new(loaded),
            path: Some(file),
            source,
        })
    }

    /// Reads a mission from JSON text; maps are read from `base_dir`.
    #[staticmethod]
    #[pyo3(signature = (text, base_dir=None))]
    fn from_json(
        py: Python<'_>,
        text: String,
        base_dir: Option<PathBuf>,
    ) -> PyResult<NativeMission> {
        let dir = base_dir.unwrap_or_default();
        let source = text.clone();
        let loaded = py
            .detach(|| session::mission_from_text(text, "<mission>", &dir))
            .map_err(|e| mission_error(py, &e, None))?;
        Ok(NativeMission {
            loaded: Arc::new(loaded),
            path: None,
            source,
        })
    }

    /// The mission as JSON text, as written.
    fn source_json(&self) -> &str {
        &self.source
    }

    /// The file it was read from, if any.
    #[getter]
    fn path(&self) -> Option<&str> {
        self.path.as_deref()
    }

    /// The folder its maps are read from.
    #[getter]
    fn base_dir(&self) -> String {
        self.loaded.dir.display().to_string()
    }

    /// The robots' names, in order.
    #[getter]
    fn robots(&self) -> Vec<String> {
        self.loaded
            .mission
            .robots
            .iter()
            .map(|r| r.name.clone())
            .collect()
    }

    /// The regions' names, in order.
    #[getter]
    fn regions(&self) -> Vec<String> {
        self.loaded
            .mission
            .environment
            .regions
            .iter()
            .map(|r| r.name.clone())
            .collect()
    }

    /// The task, as written.
    #[getter]
    fn task(&self) -> &str {
        &self.loaded.mission.task
    }
}

/// A Büchi automaton.
#[pyclass(frozen, module = "ltlteam._ltlteam")]
struct NativeAutomaton {
    ba: Buchi,
    /// The formula in Spot's syntax (the HOA name), when translated.
    spot: String,
    /// The formula in Spin's syntax (the never claim's comment).
    spin: String,
}

#[pymethods]
impl NativeAutomaton {
    /// Reads an automaton in HOA v1.
    #[staticmethod]
    fn from_hoa(py: Python<'_>, text: &str) -> PyResult<NativeAutomaton> {
        match hoa::parse_hoa(text) {
            Ok(ba) => Ok(NativeAutomaton {
                ba,
                spot: String::new(),
                spin: String::new(),
            }),
            Err(e) => Err(raise(
                py,
                "AutomatonError",
                (
                    format!("line {}, column {}: {}", e.line, e.column, e.message),
                    e.message.clone(),
                    e.line,
                    e.column,
                ),
            )),
        }
    }

    #[getter]
    fn num_states(&self) -> usize {
        self.ba.state_count()
    }

    #[getter]
    fn num_edges(&self) -> usize {
        self.ba.edge_count()
    }

    #[getter]
    fn atoms(&self) -> Vec<String> {
        self.ba.atoms.clone()
    }

    fn to_hoa(&self) -> String {
        hoa::to_hoa(&self.ba, &self.spot)
    }

    fn to_spin(&self) -> String {
        spin::to_never_claim(&self.ba, &self.spin)
    }

    fn to_dot(&self) -> String {
        dot::to_dot(&self.ba)
    }
}

fn dialect(syntax: &str) -> PyResult<Dialect> {
    Dialect::from_name(syntax).ok_or_else(|| {
        PyValueError::new_err(format!("syntax takes 'spot' or 'ltl2ba', found '{syntax}'"))
    })
}

/// Translates a formula into a Büchi automaton.
#[pyfunction]
#[pyo3(signature = (formula, syntax="spot"))]
fn translate(py: Python<'_>, formula: String, syntax: &str) -> PyResult<NativeAutomaton> {
    let dialect = dialect(syntax)?;
    let result = run_detached(
        py,
        None,
        |_| Ok(()),
        move || {
            let mut store = Store::new();
            let f = parse_with(&mut store, &formula, dialect).map_err(Err)?;
            let ba = Translator::new()
                .translate(&store, f)
                .map_err(|e| Ok(e.to_string()))?;
            Ok(NativeAutomaton {
                ba,
                spot: store.to_spot(f),
                spin: store.print(f, Syntax::Spin),
            })
        },
    )?;
    match result {
        Ok(a) => Ok(a),
        Err(Err(e)) => Err(raise(
            py,
            "FormulaError",
            (e.to_string(), e.message().to_owned(), e.line(), e.column()),
        )),
        Err(Ok(refused)) => Err(PyValueError::new_err(refused)),
    }
}

/// The planning settings, as Python gives them: keyword arguments named
/// as in [`SETTINGS`] (`None` leaves a setting unset).
fn settings(kwargs: Option<&Bound<'_, PyDict>>) -> PyResult<Settings> {
    let mut out = Settings::default();
    let Some(kwargs) = kwargs else {
        return Ok(out);
    };
    for (k, v) in kwargs.iter() {
        let name: String = k.extract()?;
        let s = table::setting(&name)
            .ok_or_else(|| PyTypeError::new_err(format!("unexpected keyword argument '{name}'")))?;
        if v.is_none() {
            continue;
        }
        let wrong = || PyTypeError::new_err(format!("{name} must be {}", s.what));
        let value = match s.kind {
            Kind::Number => table::Value::Number(v.extract::<f64>().map_err(|_| wrong())?),
            Kind::Count => table::Value::Count(v.extract::<usize>().map_err(|_| wrong())?),
            Kind::Choice(_) => table::Value::Text(v.extract::<String>().map_err(|_| wrong())?),
            Kind::Size => table::Value::Text(match v.extract::<u64>() {
                Ok(bytes) => bytes.to_string(),
                Err(_) => v.extract::<String>().map_err(|_| {
                    PyValueError::new_err(
                        "memory_limit takes a number of bytes or a size such as '8G'",
                    )
                })?,
            }),
            Kind::Automaton => table::Value::Automaton(
                v.extract::<PyRef<'_, NativeAutomaton>>()
                    .map_err(|_| wrong())?
                    .ba
                    .clone(),
            ),
        };
        out.set(s, value).map_err(|_| wrong())?;
    }
    Ok(out)
}

/// The settings table for the Python side: `(name, kind, default, help,
/// what)`.
type SettingRow = (
    &'static str,
    String,
    Option<&'static str>,
    &'static str,
    &'static str,
);

fn settings_table() -> Vec<SettingRow> {
    SETTINGS
        .iter()
        .map(|s| {
            let kind = match s.kind {
                Kind::Number => "number".to_string(),
                Kind::Count => "count".to_string(),
                Kind::Choice(words) => format!("choice:{}", words.join(",")),
                Kind::Size => "size".to_string(),
                Kind::Automaton => "automaton".to_string(),
            };
            (s.name, kind, s.default, s.help, s.what)
        })
        .collect()
}

/// A planning run's figures, as the progress callback gets them.
fn progress_dict<'py>(
    py: Python<'py>,
    p: &Progress,
    elapsed: Duration,
) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    let secs = elapsed.as_secs_f64().max(1e-3);
    d.set_item("states", p.states)?;
    d.set_item("states_per_second", p.states as f64 / secs)?;
    d.set_item("bytes", p.bytes)?;
    d.set_item("elapsed", elapsed.as_secs_f64())?;
    d.set_item("bound", p.bound.map(|b| b as f64 / 1e6))?;
    d.set_item("best", p.best.map(|b| b as f64 / 1e6))?;
    Ok(d)
}

fn planning_error(py: Python<'_>, mission: &NativeMission, e: &PlanError) -> PyErr {
    match e {
        PlanError::Unverified(_) => PyRuntimeError::new_err(e.to_string()),
        _ => mission_error(py, &mission.loaded.plan_error(e), mission.path.as_deref()),
    }
}

type Planned = Result<(Outcome, Stats, ltlteam::env::Mission), PlanError>;

/// Checks the settings on `mission`, plans it, and gives the outcome with
/// the mission as planned (objective overrides applied).
fn plan_one(
    loaded: &LoadedMission,
    settings: &Settings,
    cancel: &Arc<AtomicBool>,
    progress: &mut dyn FnMut(Progress),
) -> Result<Planned, String> {
    let mut mission = loaded.mission.clone();
    let mut options = settings
        .apply(&mut mission, Caller::Python)
        .map_err(|e| e.to_string())?;
    options.limits.cancel = Some(cancel.clone());
    Ok(
        ltlteam::plan::plan_with_progress(&mission, options, progress)
            .map(|(o, s)| (o, s, mission)),
    )
}

fn document_json(planned: (Outcome, Stats, ltlteam::env::Mission)) -> String {
    let (outcome, stats, mission) = planned;
    serde_json::to_string(&PlanDocument::new(&mission, &outcome, &stats, None))
        .expect("plan documents serialize")
}

/// Plans a mission; gives the plan document as JSON text.
#[pyfunction]
#[pyo3(signature = (mission, progress=None, **settings))]
fn plan(
    py: Python<'_>,
    mission: &NativeMission,
    progress: Option<Py<PyAny>>,
    settings: Option<&Bound<'_, PyDict>>,
) -> PyResult<String> {
    let settings = self::settings(settings)?;
    let cancel = Arc::new(AtomicBool::new(false));
    let clock = Instant::now();
    let mut last_report = clock;
    // Calls the progress callback at most every PROGRESS_EVERY.
    let mut report = move |py: Python<'_>, p: Option<Progress>| -> PyResult<()> {
        let (Some(callback), Some(p)) = (&progress, p) else {
            return Ok(());
        };
        if last_report.elapsed() < PROGRESS_EVERY {
            return Ok(());
        }
        last_report = Instant::now();
        callback.call1(py, (progress_dict(py, &p, clock.elapsed())?,))?;
        Ok(())
    };
    let loaded = mission.loaded.clone();
    let planned = if shallow_task(&loaded.mission) {
        // On this thread, without the GIL: no hand-over to a worker, whose
        // cost shows on small missions. The search's progress reports are
        // where signals are checked.
        py.detach(|| {
            let mut failure: Option<PyErr> = None;
            let mut last_check = Instant::now();
            let planned = plan_one(&loaded, &settings, &cancel, &mut |p| {
                if failure.is_some() || last_check.elapsed() < INLINE_TICK {
                    return;
                }
                last_check = Instant::now();
                let checked =
                    Python::attach(|py| py.check_signals().and_then(|()| report(py, Some(p))));
                if let Err(e) = checked {
                    failure = Some(e);
                    cancel.store(true, Ordering::Relaxed);
                }
            });
            match failure {
                Some(e) => Err(e),
                None => Ok(planned.map(|planned| planned.map(document_json))),
            }
        })?
    } else {
        let latest: Arc<Mutex<Option<Progress>>> = Arc::new(Mutex::new(None));
        let seen = latest.clone();
        let tick = move |py: Python<'_>| report(py, seen.lock().ok().and_then(|g| *g));
        let flag = cancel.clone();
        run_detached(py, Some(&cancel), tick, move || {
            plan_one(&loaded, &settings, &flag, &mut |p| {
                if let Ok(mut g) = latest.lock() {
                    *g = Some(p);
                }
            })
            .map(|planned| planned.map(document_json))
        })?
    };
    planned
        .map_err(PyValueError::new_err)?
        .map_err(|e| planning_error(py, mission, &e))
}

/// Whether the mission's task is shallow enough to plan on the caller's
/// thread, whatever its stack: the formula algorithms recurse as deep as
/// the formula is nested, and deeper tasks go to a worker with a roomy
/// stack.
fn shallow_task(mission: &ltlteam::env::Mission) -> bool {
    let mut store = Store::new();
    mission
        .parse_task(&mut store)
        .map(|f| store.depth(f) <= INLINE_DEPTH)
        .unwrap_or(true)
}

/// Plans many missions with the same settings on `workers` threads; gives
/// the plan documents as JSON text, in order.
#[pyfunction]
#[pyo3(signature = (missions, workers=None, **settings))]
fn plan_many(
    py: Python<'_>,
    missions: Vec<PyRef<'_, NativeMission>>,
    workers: Option<usize>,
    settings: Option<&Bound<'_, PyDict>>,
) -> PyResult<Vec<String>> {
    let settings = self::settings(settings)?;
    if let Some(m) = missions.first() {
        // Bad settings are refused before any work starts.
        settings
            .apply(&mut m.loaded.mission.clone(), Caller::Python)
            .map_err(value_error)?;
    }
    if workers == Some(0) {
        return Err(PyValueError::new_err("workers must be at least 1"));
    }
    let workers = workers
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()))
        .min(missions.len().max(1));
    let shared: Vec<Arc<LoadedMission>> = missions.iter().map(|m| m.loaded.clone()).collect();
    let cancel = Arc::new(AtomicBool::new(false));
    let flag = cancel.clone();
    let results = run_detached(
        py,
        Some(&cancel),
        |_| Ok(()),
        move || {
            let next = AtomicUsize::new(0);
            let results: Vec<Mutex<Option<Result<Planned, String>>>> =
                shared.iter().map(|_| Mutex::new(None)).collect();
            std::thread::scope(|s| {
                for _ in 0..workers {
                    let spawned = std::thread::Builder::new()
                        .stack_size(STACK_BYTES)
                        .spawn_scoped(s, || loop {
                            if flag.load(Ordering::Relaxed) {
                                break;
                            }
                            let i = next.fetch_add(1, Ordering::Relaxed);
                            let Some(loaded) = shared.get(i) else { break };
                            let r = plan_one(loaded, &settings, &flag, &mut |_| {});
                            if let Ok(mut slot) = results[i].lock() {
                                *slot = Some(r);
                            }
                        });
                    if spawned.is_err() {
                        // Fewer threads than asked for: the others take the work.
                        break;
                    }
                }
            });
            results
                .into_iter()
                .map(|slot| slot.into_inner().ok().flatten())
                .collect::<Vec<_>>()
        },
    )?;
    let mut out = Vec::with_capacity(results.len());
    for (i, r) in results.into_iter().enumerate() {
        let r = r.ok_or_else(|| PyRuntimeError::new_err("a planning thread failed"))?;
        let planned = r
            .map_err(PyValueError::new_err)?
            .map_err(|e| planning_error(py, &missions[i], &e))?;
        out.push(document_json(planned));
    }
    Ok(out)
}

/// A facade error as Python's `ValueError`, with its message.
/// Revises a plan while the team runs; gives the revised plan document as
/// JSON text.
#[pyfunction]
#[pyo3(signature = (mission, plan, at, block, block_edges, lose, at_region, task, repair, **settings))]
#[allow(clippy::too_many_arguments)] // Python's keywords, one each
fn revise(
    py: Python<'_>,
    mission: &NativeMission,
    plan: &str,
    at: usize,
    block: Vec<String>,
    block_edges: Vec<(String, String)>,
    lose: Vec<String>,
    at_region: Vec<(String, String)>,
    task: Option<String>,
    repair: bool,
    settings: Option<&Bound<'_, PyDict>>,
) -> PyResult<String> {
    let settings = self::settings(settings)?;
    let doc = read_document(plan)?;
    let loaded = mission.loaded.clone();
    let mut planned = loaded.mission.clone();
    let mut options = settings
        .apply(&mut planned, Caller::Python)
        .map_err(value_error)?;
    if settings.suffix_weight.is_none() {
        if let Some(w) = doc
            .cost
            .as_ref()
            .and_then(|c| u64::try_from(c.suffix_weight.0).ok())
            .filter(|&w| w > 0)
        {
            planned.objective.suffix_weight = w;
        }
    }
    let cancel = Arc::new(AtomicBool::new(false));
    options.limits.cancel = Some(cancel.clone());
    let req = ltlteam::revision::Request {
        at,
        block,
        block_edges,
        lose,
        at_region,
        task,
        repair,
        of: None,
    };
    let result = run_detached(
        py,
        Some(&cancel),
        |_| Ok(()),
        move || {
            ltlteam::revision::revise(
                &planned,
                &doc,
                &req,
                options,
                ltlteam::revision::Spelling::Python,
                &mut |_| {},
            )
            .map(|r| serde_json::to_string(&r.document).expect("plan documents serialize"))
        },
    )?;
    result.map_err(|e| {
        let source = std::error::Error::source(&e).and_then(|s| s.downcast_ref::<PlanError>());
        match (e.kind(), source) {
            (_, Some(PlanError::Unverified(_))) => PyRuntimeError::new_err(e.to_string()),
            (ltlteam::ErrorKind::Revision, _) => raise(py, "RevisionError", (e.to_string(),)),
            _ => value_error(e),
        }
    })
}

fn value_error(e: ltlteam::Error) -> PyErr {
    PyValueError::new_err(e.to_string())
}

fn read_document(text: &str) -> PyResult<PlanDocument> {
    PlanDocument::from_json(text).map_err(|e| PyValueError::new_err(format!("the plan: {e}")))
}

/// Verifies a plan document against its mission; gives `{"valid", "message",
/// "cost"}` as JSON text. Under `lasso="accepting"` (the mission's, or the
/// setting's) the paper's cut is checked too, on the task's automaton or on
/// the `automaton` setting's.
#[pyfunction]
#[pyo3(signature = (mission, plan, **settings))]
fn verify(
    py: Python<'_>,
    mission: &NativeMission,
    plan: &str,
    settings: Option<&Bound<'_, PyDict>>,
) -> PyResult<String> {
    let settings = self::settings(settings)?;
    let doc = read_document(plan)?;
    let mut checked = mission.loaded.mission.clone();
    settings
        .apply(&mut checked, Caller::Python)
        .map_err(value_error)?;
    if settings.automaton.is_some() && checked.objective.lasso != ltlteam::env::LassoMode::Accepting
    {
        return Err(PyValueError::new_err(
            "automaton is read only to check the cut of lasso='accepting', and the lasso is free (add lasso='accepting' if the plan was made under it)",
        ));
    }
    let weight = doc
        .cost
        .as_ref()
        .map_or(Thousandths(checked.objective.suffix_weight as u128), |c| {
            c.suffix_weight
        });
    let automaton = settings.automaton.clone();
    let verdict = run_detached(
        py,
        None,
        |_| Ok(()),
        move || session::verify_with_cut(&checked, &doc, automaton, "verify(..., automaton=...)"),
    )?
    .map_err(value_error)?;
    let v = match verdict {
        session::Verdict::Holds(r) => serde_json::json!({
            "valid": true,
            "message": format!(
                "valid: prefix cost {}, suffix cost {}, objective {}",
                Thousandths(r.prefix_cost as u128),
                Thousandths(r.suffix_cost as u128),
                Millionths(r.objective)
            ),
            "cost": {
                "prefix": Thousandths(r.prefix_cost as u128),
                "suffix": Thousandths(r.suffix_cost as u128),
                "suffix_weight": weight,
                "objective": Millionths(r.objective),
            },
        }),
        session::Verdict::Fails(why) => {
            serde_json::json!({"valid": false, "message": why, "cost": null})
        }
    };
    Ok(v.to_string())
}

/// What to draw of a plan document, once the verifier has passed it.
fn drawing(mission: &NativeMission, plan: &str) -> PyResult<ltlteam::render::Drawing> {
    let doc = read_document(plan)?;
    session::require_valid(&mission.loaded.mission, &doc).map_err(value_error)?;
    doc.to_drawing(&mission.loaded.mission)
        .map_err(PyValueError::new_err)
}

/// The plan drawn over its workspace, as SVG.
#[pyfunction]
fn render_svg(mission: &NativeMission, plan: &str) -> PyResult<String> {
    ltlteam::render::svg(&mission.loaded.mission, &drawing(mission, plan)?)
        .map_err(PyValueError::new_err)
}

/// A self-contained page that animates the plan.
#[pyfunction]
fn render_html(mission: &NativeMission, plan: &str) -> PyResult<String> {
    ltlteam::render::html(&mission.loaded.mission, &drawing(mission, plan)?)
        .map_err(PyValueError::new_err)
}

/// Each robot's waypoints, as JSON text (schema `ltlteam/waypoints/v1`).
#[pyfunction]
fn waypoints(mission: &NativeMission, plan: &str) -> PyResult<String> {
    let d = drawing(mission, plan)?;
    let routes = ltlteam::render::waypoints::routes(&mission.loaded.mission, &d)
        .map_err(PyValueError::new_err)?;
    let mut doc = WaypointsDocument::new(&d, &routes);
    doc.set_classes(&mission.loaded.mission);
    Ok(serde_json::to_string(&doc).expect("waypoint documents serialize"))
}

/// A schedule for the plan (schema `ltlteam/schedule/v1`): the minimal
/// one, or the lockstep one.
#[pyfunction]
#[pyo3(signature = (mission, plan, lockstep=false))]
fn schedule(
    py: Python<'_>,
    mission: &NativeMission,
    plan: &str,
    lockstep: bool,
) -> PyResult<String> {
    let doc = read_document(plan)?;
    let m = mission.loaded.mission.clone();
    run_detached(
        py,
        None,
        |_| Ok(()),
        move || {
            session::require_valid(&m, &doc)?;
            let scheduled = ltlteam::schedule::execution(&m, &doc)?;
            let schedule = if lockstep {
                ltlteam::exec::Schedule::lockstep(&scheduled.execution)
            } else {
                ltlteam::schedule::schedule_for(&m, &scheduled)?.schedule
            };
            Ok(scheduled.document(&schedule).to_json_pretty())
        },
    )?
    .map_err(value_error)
}

/// The controllers of the plan's moves and waits, as JSON text (schema
/// `ltlteam/controllers/v1`), each checked at its vertices.
#[pyfunction]
#[pyo3(signature = (mission, plan, speed=1.0, radius=0.0))]
fn controllers(mission: &NativeMission, plan: &str, speed: f64, radius: f64) -> PyResult<String> {
    let doc = read_document(plan)?;
    let m = &mission.loaded.mission;
    session::require_valid(m, &doc).map_err(value_error)?;
    let made = ltlteam::motion::plan_controllers(m, &doc, speed, radius).map_err(value_error)?;
    let out = ltlteam::motion::controllers_document(m, &made, speed);
    Ok(serde_json::to_string(&out).expect("controllers serialize"))
}

/// The plan's controllers as a velocity field, for executors that drive
/// robots by velocity: `velocity(region, next, x, y)` is the velocity the
/// controller of the move from `region` to `next` (or of staying in
/// `region`, `next` None) gives at the point. A move or wait the plan does
/// not make gets its controller when first asked for, checked like the
/// others.
#[pyclass(module = "ltlteam._ltlteam")]
struct NativeField {
    mission: ltlteam::env::Mission,
    made: ltlteam::motion::Made,
    speed: f64,
    by_use: std::collections::HashMap<(usize, Option<usize>), usize>,
}

impl NativeField {
    /// The controller of a move or wait, made and checked when first
    /// asked for.
    fn index_of(
        &mut self,
        key: (usize, Option<usize>),
        region: &str,
        next: Option<&str>,
    ) -> PyResult<usize> {
        if let Some(&k) = self.by_use.get(&key) {
            return Ok(k);
        }
        let env = &self.mission.environment;
        if let Some(r) = key.1 {
            let (a, b) = (
                ltlteam::env::RegionId(key.0 as u32),
                ltlteam::env::RegionId(r as u32),
            );
            if env.move_cost(a, b).is_none() {
                return Err(PyValueError::new_err(format!(
                    "{region} and {} are not adjacent: no controller drives between them",
                    next.unwrap_or_default()
                )));
            }
        }
        let made = &mut self.made;
        let c = ltlteam::motion_geometry::controllers(
            &self.mission,
            &made.workspace,
            &[key],
            self.speed,
        )
        .map_err(|e| PyValueError::new_err(e.0))?;
        for c in &c {
            let ring = made.workspace.ring(c.region).expect("made");
            let next = c.exit.and_then(|r| made.workspace.ring(r));
            ltlteam::motion_geometry::check::check(c, ring, next, self.speed)
                .map_err(|b| PyValueError::new_err(b.0))?;
        }
        made.controllers.extend(c);
        let k = made.controllers.len() - 1;
        self.by_use.insert(key, k);
        Ok(k)
    }
}

#[pymethods]
impl NativeField {
    #[new]
    #[pyo3(signature = (mission, plan, speed=1.0, radius=0.0))]
    fn new(mission: &NativeMission, plan: &str, speed: f64, radius: f64) -> PyResult<NativeField> {
        let doc = read_document(plan)?;
        let m = mission.loaded.mission.clone();
        session::require_valid(&m, &doc).map_err(value_error)?;
        let made =
            ltlteam::motion::plan_controllers(&m, &doc, speed, radius).map_err(value_error)?;
        let by_use = made
            .controllers
            .iter()
            .enumerate()
            .map(|(k, c)| ((c.region, c.exit), k))
            .collect();
        Ok(NativeField {
            mission: m,
            made,
            speed,
            by_use,
        })
    }

    /// The velocity at (x, y) under the controller of the move from
    /// `region` to `next` (None: staying); outside the region, back
    /// towards it.
    #[pyo3(signature = (region, next, x, y))]
    fn velocity(
        &mut self,
        region: &str,
        next: Option<&str>,
        x: f64,
        y: f64,
    ) -> PyResult<(f64, f64)> {
        let env = &self.mission.environment;
        let id = |name: &str| {
            env.region(name)
                .map(|r| r.index())
                .ok_or_else(|| PyValueError::new_err(format!("the mission has no region '{name}'")))
        };
        let q = id(region)?;
        // A "move" into the region itself is staying.
        let key = (q, next.map(id).transpose()?.filter(|&n| n != q));
        let k = self.index_of(key, region, next)?;
        let x = [x, y];
        let in_cell = self.made.controllers[k].cell_at(x).is_some();
        // Across the exit already: the next region's staying controller
        // takes it in.
        let across = !in_cell
            && key
                .1
                .and_then(|r| self.made.workspace.ring(r))
                .is_some_and(|ring| ltlteam::motion_geometry::geometry::inside(ring, x, 0.0));
        let v = if in_cell {
            self.made.controllers[k].velocity(x)
        } else if across {
            let r = key.1.expect("a move");
            let stay = self.index_of((r, None), next.unwrap_or_default(), None)?;
            self.made.controllers[stay].velocity_or_back(x, self.speed)
        } else {
            self.made.controllers[k].velocity_or_back(x, self.speed)
        };
        Ok((v[0], v[1]))
    }

    /// The speed the field was made for.
    #[getter]
    fn speed(&self) -> f64 {
        self.speed
    }
}

/// The team's trace under the controllers, as JSON text (schema
/// `ltlteam/trace/v1`).
#[pyfunction]
#[pyo3(signature = (mission, plan, speed=1.0, dt=None, unicycle=None, radius=0.0))]
fn trace(
    py: Python<'_>,
    mission: &NativeMission,
    plan: &str,
    speed: f64,
    dt: Option<f64>,
    unicycle: Option<f64>,
    radius: f64,
) -> PyResult<String> {
    let doc = read_document(plan)?;
    let m = mission.loaded.mission.clone();
    run_detached(
        py,
        None,
        |_| Ok(()),
        move || {
            session::require_valid(&m, &doc)?;
            let reach = radius + unicycle.unwrap_or(0.0).max(0.0);
            let made = ltlteam::motion::plan_controllers(&m, &doc, speed, reach)?;
            let (_, t) = ltlteam::motion::trace(&m, &doc, &made, dt, unicycle, None)?;
            Ok(serde_json::to_string(&t).expect("traces serialize"))
        },
    )?
    .map_err(value_error)
}

/// The workspace's geometry: each region's point (`at`, else its polygon's
/// centroid, else none) and polygon, the edges, and the robots' starts.
#[pyfunction]
fn geometry(mission: &NativeMission) -> String {
    let env = &mission.loaded.mission.environment;
    let regions: Vec<serde_json::Value> = env
        .regions
        .iter()
        .map(|r| {
            let point = r.at.or_else(|| {
                r.polygon
                    .as_ref()
                    .map(|p| ltlteam::env::polygons::centroid(p))
            });
            serde_json::json!({"name": r.name, "point": point, "polygon": r.polygon})
        })
        .collect();
    let edges: Vec<[&str; 2]> = env
        .edges
        .iter()
        .map(|&(a, b, _)| {
            [
                env.regions[a.index()].name.as_str(),
                env.regions[b.index()].name.as_str(),
            ]
        })
        .collect();
    let m = &mission.loaded.mission;
    let robots: Vec<serde_json::Value> = m
        .robots
        .iter()
        .map(|r| serde_json::json!({"name": r.name, "start": env.regions[r.start.index()].name}))
        .collect();
    serde_json::json!({"regions": regions, "edges": edges, "robots": robots}).to_string()
}

/// The region's polygon, or why there is none (an unknown name, with the
/// nearest known one; a region without a polygon).
fn polygon_of<'m>(mission: &'m NativeMission, region: &str) -> PyResult<&'m [[f64; 2]]> {
    let env = &mission.loaded.mission.environment;
    let Some(id) = env.region(region) else {
        let names = env.regions.iter().map(|r| r.name.as_str());
        let hint = ltlteam::env::suggest(region, names)
            .map(|s| format!("; {s}"))
            .unwrap_or_default();
        return Err(PyValueError::new_err(format!(
            "the mission has no region '{region}'{hint}"
        )));
    };
    env.regions[id.index()]
        .polygon
        .as_deref()
        .ok_or_else(|| PyValueError::new_err(format!("the region '{region}' has no polygon")))
}

/// Whether the point (x, y) lies in the region's polygon (its border
/// counts as inside).
#[pyfunction]
fn contains(mission: &NativeMission, region: &str, x: f64, y: f64) -> PyResult<bool> {
    Ok(ltlteam::env::polygons::contains(
        polygon_of(mission, region)?,
        [x, y],
    ))
}

/// The region whose polygon holds the point (x, y), the `hint` regions
/// tried first; `None` when none does.
#[pyfunction]
#[pyo3(signature = (mission, x, y, hint = Vec::new()))]
fn region_at(
    mission: &NativeMission,
    x: f64,
    y: f64,
    hint: Vec<String>,
) -> PyResult<Option<String>> {
    let env = &mission.loaded.mission.environment;
    for name in &hint {
        if ltlteam::env::polygons::contains(polygon_of(mission, name)?, [x, y]) {
            return Ok(Some(name.clone()));
        }
    }
    Ok(env
        .regions
        .iter()
        .find(|r| {
            r.polygon
                .as_deref()
                .is_some_and(|p| ltlteam::env::polygons::contains(p, [x, y]))
        })
        .map(|r| r.name.clone()))
}

/// The native module.
#[pymodule]
fn _ltlteam(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<NativeMission>()?;
    m.add_class::<NativeAutomaton>()?;
    m.add_class::<NativeField>()?;
    m.add_function(wrap_pyfunction!(translate, m)?)?;
    m.add_function(wrap_pyfunction!(plan, m)?)?;
    m.add_function(wrap_pyfunction!(plan_many, m)?)?;
    m.add_function(wrap_pyfunction!(verify, m)?)?;
    m.add_function(wrap_pyfunction!(revise, m)?)?;
    m.add_function(wrap_pyfunction!(render_svg, m)?)?;
    m.add_function(wrap_pyfunction!(render_html, m)?)?;
    m.add_function(wrap_pyfunction!(waypoints, m)?)?;
    m.add_function(wrap_pyfunction!(schedule, m)?)?;
    m.add_function(wrap_pyfunction!(controllers, m)?)?;
    m.add_function(wrap_pyfunction!(trace, m)?)?;
    m.add_function(wrap_pyfunction!(geometry, m)?)?;
    m.add_function(wrap_pyfunction!(contains, m)?)?;
    m.add_function(wrap_pyfunction!(region_at, m)?)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add("SETTINGS", settings_table())?;
    Ok(())
}
