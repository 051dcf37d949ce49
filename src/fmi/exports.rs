//! The C boundary: one generic function per `fmi2*` function, and [`export_fmi2!`] which
//! exports them with the standard names for one model.
//!
//! Each function converts raw pointers into slices and strings (refusing NULL where a value
//! is needed), runs the safe [`Instance`] method under `catch_unwind`, and maps the result to
//! an `fmi2Status`. A panic never unwinds into the master: it becomes `fmi2Fatal` with a log
//! message, and the instance refuses further work.
//!
//! [`export_fmi2!`]: crate::export_fmi2

#![allow(clippy::missing_safety_doc)]

use std::ffi::{CStr, c_char, c_void};
use std::panic::{AssertUnwindSafe, catch_unwind};

use fmi_sys::fmi2 as sys;

use super::instance::{Instance, Phase, Snapshot, Status};
use super::logging::{Logger, Severity, log_raw, to_c_string};
use super::model::Model;
use super::uri::file_uri_to_path;

/// Marks a live component of this project; a pointer whose first word differs is refused.
const COMPONENT_MAGIC: u64 = 0x4E44_4F53_4D43_4932; // "NDOSMCI2"
/// Marks a live FMU state snapshot.
const SNAPSHOT_MAGIC: u64 = 0x4E44_4F53_4D43_5332; // "NDOSMCS2"

/// 64-bit FNV-1a of a model's GUID: tells the models of this project apart with a plain
/// integer, so that a component or FMU state of another model is refused without reading
/// anything of it beyond its fixed header.
const fn model_tag(guid: &str) -> u64 {
    let bytes = guid.as_bytes();
    let mut hash: u64 = 0xcbf2_9ce4_8422_2325;
    let mut i = 0;
    while i < bytes.len() {
        hash = (hash ^ bytes[i] as u64).wrapping_mul(0x0000_0100_0000_01B3);
        i += 1;
    }
    hash
}

/// The first 16 bytes of every object whose pointer this library hands to a master.
#[repr(C)]
#[derive(Clone, Copy, PartialEq, Eq)]
struct Header {
    magic: u64,
    tag: u64,
}

impl Header {
    fn new<M: Model>(magic: u64) -> Self {
        Self {
            magic,
            tag: model_tag(M::GUID),
        }
    }

    /// Whether `ptr` starts with this header. Only the two integers are read.
    ///
    /// # Safety
    /// `ptr` is non-NULL and points to at least 16 readable bytes: by the FMI contract it is
    /// a pointer this library returned (possibly for another model, which is refused).
    unsafe fn is_at(self, ptr: *const c_void) -> bool {
        // SAFETY: see above; the read is unaligned-safe and of plain integers.
        let found = unsafe { ptr.cast::<Header>().read_unaligned() };
        found == self
    }
}

#[repr(C)]
struct Component<M: Model> {
    header: Header,
    instance: Instance<M>,
}

#[repr(C)]
struct BoxedSnapshot<M: Model> {
    header: Header,
    snapshot: Snapshot<M>,
}

fn to_status(status: Status) -> sys::fmi2Status {
    match status {
        Status::Ok => sys::fmi2Status_fmi2OK,
        Status::Warning => sys::fmi2Status_fmi2Warning,
        Status::Discard => sys::fmi2Status_fmi2Discard,
        Status::Error => sys::fmi2Status_fmi2Error,
        Status::Fatal => sys::fmi2Status_fmi2Fatal,
    }
}

fn panic_message(payload: &(dyn std::any::Any + Send)) -> String {
    if let Some(text) = payload.downcast_ref::<&str>() {
        (*text).to_string()
    } else if let Some(text) = payload.downcast_ref::<String>() {
        text.clone()
    } else {
        "panic".to_string()
    }
}

/// The component behind `c`, if it is one of ours for model `M`.
unsafe fn component<'a, M: Model>(c: sys::fmi2Component) -> Option<&'a mut Component<M>> {
    if c.is_null() {
        return None;
    }
    // SAFETY: a non-NULL component is, by the FMI contract, a pointer this library returned
    // from fmi2Instantiate; the header catches a freed instance (its magic is cleared) or one
    // of another model in the common cases.
    unsafe {
        if !Header::new::<M>(COMPONENT_MAGIC).is_at(c) {
            return None;
        }
        Some(&mut *c.cast::<Component<M>>())
    }
}

/// Run `body` on the instance behind `c`, catching panics. An instance in phase Fatal
/// refuses the call before any argument is looked at.
unsafe fn with_instance<M: Model>(
    c: sys::fmi2Component,
    function: &'static str,
    body: impl FnOnce(&mut Instance<M>) -> Status,
) -> sys::fmi2Status {
    unsafe { guarded::<M>(c, function, false, body) }
}

/// [`with_instance`] that also runs in phase Fatal (releasing memory must always work).
unsafe fn with_instance_even_if_fatal<M: Model>(
    c: sys::fmi2Component,
    function: &'static str,
    body: impl FnOnce(&mut Instance<M>) -> Status,
) -> sys::fmi2Status {
    unsafe { guarded::<M>(c, function, true, body) }
}

unsafe fn guarded<M: Model>(
    c: sys::fmi2Component,
    function: &'static str,
    even_if_fatal: bool,
    body: impl FnOnce(&mut Instance<M>) -> Status,
) -> sys::fmi2Status {
    // SAFETY: see `component`.
    let Some(component) = (unsafe { component::<M>(c) }) else {
        return sys::fmi2Status_fmi2Error;
    };
    if !even_if_fatal && component.instance.phase() == Phase::Fatal {
        return to_status(component.instance.refuse_fatal(function));
    }
    let instance: *mut Instance<M> = &mut component.instance;
    // SAFETY: `instance` stays valid during the call; after a panic it is only used to
    // record the fatal state, which is plain field writes and a log call.
    match catch_unwind(AssertUnwindSafe(|| body(unsafe { &mut *instance }))) {
        Ok(status) => to_status(status),
        Err(payload) => {
            let message = panic_message(payload.as_ref());
            let _ = catch_unwind(AssertUnwindSafe(|| unsafe {
                (*instance).make_fatal(function, &message)
            }));
            sys::fmi2Status_fmi2Fatal
        }
    }
}

/// A slice from a C array; NULL is accepted only for an empty array.
unsafe fn slice<'a, T>(ptr: *const T, len: usize) -> Option<&'a [T]> {
    if len == 0 {
        Some(&[])
    } else if ptr.is_null() {
        None
    } else {
        // SAFETY: the master passes an array of `len` elements.
        Some(unsafe { std::slice::from_raw_parts(ptr, len) })
    }
}

/// A mutable slice from a C array; NULL is accepted only for an empty array.
unsafe fn slice_mut<'a, T>(ptr: *mut T, len: usize) -> Option<&'a mut [T]> {
    if len == 0 {
        Some(&mut [])
    } else if ptr.is_null() {
        None
    } else {
        // SAFETY: the master passes an array of `len` elements.
        Some(unsafe { std::slice::from_raw_parts_mut(ptr, len) })
    }
}

fn null_argument(instance: &mut Instance<impl Model>, function: &str, what: &str) -> Status {
    instance.fail(function, &format!("{what} is NULL"))
}

/// A string from a C string, or `None` for NULL.
unsafe fn string(ptr: sys::fmi2String) -> Option<String> {
    if ptr.is_null() {
        None
    } else {
        // SAFETY: the master passes a NUL-terminated string.
        Some(
            unsafe { CStr::from_ptr(ptr) }
                .to_string_lossy()
                .into_owned(),
        )
    }
}

/// `fmi2GetTypesPlatform`
pub fn get_types_platform() -> *const c_char {
    sys::fmi2TypesPlatform.as_ptr().cast()
}

/// `fmi2GetVersion`
pub fn get_version() -> *const c_char {
    sys::fmi2Version.as_ptr().cast()
}

/// `fmi2Instantiate`: checks name, FMU type, GUID, callbacks and resource location.
pub unsafe fn instantiate<M: Model>(
    instance_name: sys::fmi2String,
    fmu_type: sys::fmi2Type,
    guid: sys::fmi2String,
    resource_location: sys::fmi2String,
    functions: *const sys::fmi2CallbackFunctions,
    _visible: sys::fmi2Boolean,
    logging_on: sys::fmi2Boolean,
) -> sys::fmi2Component {
    let result = catch_unwind(AssertUnwindSafe(|| unsafe {
        instantiate_checked::<M>(
            instance_name,
            fmu_type,
            guid,
            resource_location,
            functions,
            logging_on != 0,
        )
    }));
    result.unwrap_or(std::ptr::null_mut())
}

unsafe fn instantiate_checked<M: Model>(
    instance_name: sys::fmi2String,
    fmu_type: sys::fmi2Type,
    guid: sys::fmi2String,
    resource_location: sys::fmi2String,
    functions: *const sys::fmi2CallbackFunctions,
    logging_on: bool,
) -> sys::fmi2Component {
    if functions.is_null() {
        return std::ptr::null_mut();
    }
    // SAFETY: non-NULL, provided by the master for the life of the instance; copied here.
    let callbacks = unsafe { *functions };
    let name = unsafe { string(instance_name) };
    let display_name = name.clone().unwrap_or_else(|| "?".to_string());
    let refuse = |message: String| {
        log_raw(
            callbacks.logger,
            callbacks.componentEnvironment,
            &to_c_string(&display_name),
            Severity::Error,
            &format!("fmi2Instantiate: {message}"),
        );
        std::ptr::null_mut()
    };
    let Some(name) = name.filter(|n| !n.trim().is_empty()) else {
        return refuse("instanceName is NULL, empty or only white space".to_string());
    };
    if fmu_type != sys::fmi2Type_fmi2CoSimulation {
        return refuse(format!(
            "{} supports only fmi2CoSimulation (fmuType {}), got fmuType {fmu_type}",
            M::INFO.identifier,
            sys::fmi2Type_fmi2CoSimulation
        ));
    }
    match unsafe { string(guid) } {
        Some(g) if g == M::GUID => {}
        Some(g) => {
            return refuse(format!(
                "GUID {g} does not match this binary's GUID {}: the modelDescription.xml and the binary are from different builds",
                M::GUID
            ));
        }
        None => return refuse("fmuGUID is NULL".to_string()),
    }
    let logger = Logger::new(
        callbacks.logger,
        callbacks.componentEnvironment,
        &name,
        logging_on,
    );
    match unsafe { string(resource_location) } {
        None => {}
        Some(location) => match file_uri_to_path(&location) {
            Ok(path) => logger.log(Severity::Event, &format!("resources at {}", path.display())),
            // The FMUs need no resource, so an unusable location is worth a warning only.
            Err(reason) => logger.log(
                Severity::Warning,
                &format!("fmi2Instantiate: fmuResourceLocation ignored: {reason}"),
            ),
        },
    }
    let component = Box::new(Component::<M> {
        header: Header::new::<M>(COMPONENT_MAGIC),
        instance: Instance::new(logger),
    });
    Box::into_raw(component).cast::<c_void>()
}

/// `fmi2FreeInstance`
pub unsafe fn free_instance<M: Model>(c: sys::fmi2Component) {
    let _ = catch_unwind(AssertUnwindSafe(|| unsafe {
        if let Some(component) = component::<M>(c) {
            // Clear the magic so that a use after free is refused in most cases.
            component.header.magic = 0;
            drop(Box::from_raw(c.cast::<Component<M>>()));
        }
    }));
}

/// `fmi2SetDebugLogging`
pub unsafe fn set_debug_logging<M: Model>(
    c: sys::fmi2Component,
    logging_on: sys::fmi2Boolean,
    n_categories: usize,
    categories: *const sys::fmi2String,
) -> sys::fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2SetDebugLogging", |inst| {
            let Some(pointers) = slice(categories, n_categories) else {
                return null_argument(inst, "fmi2SetDebugLogging", "categories");
            };
            let mut names = Vec::with_capacity(pointers.len());
            for &p in pointers {
                match string(p) {
                    Some(name) => names.push(name),
                    None => return null_argument(inst, "fmi2SetDebugLogging", "a category name"),
                }
            }
            inst.set_debug_logging(logging_on != 0, &names)
        })
    }
}

/// `fmi2SetupExperiment`
pub unsafe fn setup_experiment<M: Model>(
    c: sys::fmi2Component,
    _tolerance_defined: sys::fmi2Boolean,
    _tolerance: sys::fmi2Real,
    start_time: sys::fmi2Real,
    stop_time_defined: sys::fmi2Boolean,
    stop_time: sys::fmi2Real,
) -> sys::fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2SetupExperiment", |inst| {
            if inst.traces_calls() {
                inst.trace(&format!(
                    "fmi2SetupExperiment(startTime={start_time}, stopTimeDefined={stop_time_defined}, stopTime={stop_time})"
                ));
            }
            inst.setup_experiment(start_time, (stop_time_defined != 0).then_some(stop_time))
        })
    }
}

macro_rules! simple_call {
    ($(#[$doc:meta])* $name:ident, $fmi:literal, $method:ident) => {
        $(#[$doc])*
        pub unsafe fn $name<M: Model>(c: sys::fmi2Component) -> sys::fmi2Status {
            unsafe {
                with_instance::<M>(c, $fmi, |inst| {
                    if inst.traces_calls() {
                        inst.trace(concat!($fmi, "()"));
                    }
                    inst.$method()
                })
            }
        }
    };
}

simple_call!(
    /// `fmi2EnterInitializationMode`
    enter_initialization_mode, "fmi2EnterInitializationMode", enter_initialization_mode);
simple_call!(
    /// `fmi2ExitInitializationMode`
    exit_initialization_mode, "fmi2ExitInitializationMode", exit_initialization_mode);
simple_call!(
    /// `fmi2Terminate`
    terminate, "fmi2Terminate", terminate);
simple_call!(
    /// `fmi2Reset`
    reset, "fmi2Reset", reset);

macro_rules! getter {
    ($(#[$doc:meta])* $name:ident, $fmi:literal, $ctype:ty, $method:ident, $convert:expr, $rtype:ty) => {
        $(#[$doc])*
        pub unsafe fn $name<M: Model>(
            c: sys::fmi2Component,
            vr: *const sys::fmi2ValueReference,
            nvr: usize,
            value: *mut $ctype,
        ) -> sys::fmi2Status {
            unsafe {
                with_instance::<M>(c, $fmi, |inst| {
                    if let Err(status) = inst.require_get($fmi) {
                        return status;
                    }
                    let (Some(vrs), Some(out)) = (slice(vr, nvr), slice_mut(value, nvr)) else {
                        return null_argument(inst, $fmi, "vr or value");
                    };
                    let mut values: Vec<$rtype> = vec![Default::default(); nvr];
                    let status = inst.$method(vrs, &mut values);
                    if status == Status::Ok {
                        for (slot, v) in out.iter_mut().zip(&values) {
                            *slot = $convert(*v);
                        }
                        if inst.traces_calls() {
                            inst.trace(&Instance::<M>::describe_values($fmi, vrs, &values));
                        }
                    }
                    status
                })
            }
        }
    };
}

/// `fmi2GetReal`: writes directly into the master's array, without an allocation.
pub unsafe fn get_real<M: Model>(
    c: sys::fmi2Component,
    vr: *const sys::fmi2ValueReference,
    nvr: usize,
    value: *mut sys::fmi2Real,
) -> sys::fmi2Status {
    const F: &str = "fmi2GetReal";
    unsafe {
        with_instance::<M>(c, F, |inst| {
            if let Err(status) = inst.require_get(F) {
                return status;
            }
            let (Some(vrs), Some(out)) = (slice(vr, nvr), slice_mut(value, nvr)) else {
                return null_argument(inst, F, "vr or value");
            };
            let status = inst.get_real(vrs, out);
            if status == Status::Ok && inst.traces_calls() {
                inst.trace(&Instance::<M>::describe_values(F, vrs, out));
            }
            status
        })
    }
}

getter!(
    /// `fmi2GetInteger`
    get_integer, "fmi2GetInteger", sys::fmi2Integer, get_integer, |v: i32| v, i32);
getter!(
    /// `fmi2GetBoolean`
    get_boolean, "fmi2GetBoolean", sys::fmi2Boolean, get_boolean,
    |v: bool| sys::fmi2Boolean::from(v), bool);

/// `fmi2GetString`
pub unsafe fn get_string<M: Model>(
    c: sys::fmi2Component,
    vr: *const sys::fmi2ValueReference,
    nvr: usize,
    _value: *mut sys::fmi2String,
) -> sys::fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2GetString", |inst| match slice(vr, nvr) {
            Some(vrs) => inst.get_string(vrs),
            None => null_argument(inst, "fmi2GetString", "vr"),
        })
    }
}

/// The common part of `fmi2SetReal`, `fmi2SetInteger` and `fmi2SetBoolean`: phase first,
/// then the arrays, a trace when `logAll` is on, then `apply`.
unsafe fn set_values<M: Model, C: std::fmt::Debug>(
    c: sys::fmi2Component,
    function: &'static str,
    vr: *const sys::fmi2ValueReference,
    nvr: usize,
    value: *const C,
    apply: impl FnOnce(&mut Instance<M>, &[u32], &[C]) -> Status,
) -> sys::fmi2Status {
    unsafe {
        with_instance::<M>(c, function, |inst| {
            if let Err(status) = inst.require_set(function) {
                return status;
            }
            let (Some(vrs), Some(values)) = (slice(vr, nvr), slice(value, nvr)) else {
                return null_argument(inst, function, "vr or value");
            };
            if inst.traces_calls() {
                inst.trace(&Instance::<M>::describe_values(function, vrs, values));
            }
            apply(inst, vrs, values)
        })
    }
}

/// `fmi2SetReal`
pub unsafe fn set_real<M: Model>(
    c: sys::fmi2Component,
    vr: *const sys::fmi2ValueReference,
    nvr: usize,
    value: *const sys::fmi2Real,
) -> sys::fmi2Status {
    unsafe { set_values::<M, _>(c, "fmi2SetReal", vr, nvr, value, Instance::set_real) }
}

/// `fmi2SetInteger`
pub unsafe fn set_integer<M: Model>(
    c: sys::fmi2Component,
    vr: *const sys::fmi2ValueReference,
    nvr: usize,
    value: *const sys::fmi2Integer,
) -> sys::fmi2Status {
    unsafe { set_values::<M, _>(c, "fmi2SetInteger", vr, nvr, value, Instance::set_integer) }
}

/// `fmi2SetBoolean`
pub unsafe fn set_boolean<M: Model>(
    c: sys::fmi2Component,
    vr: *const sys::fmi2ValueReference,
    nvr: usize,
    value: *const sys::fmi2Boolean,
) -> sys::fmi2Status {
    unsafe {
        set_values::<M, _>(c, "fmi2SetBoolean", vr, nvr, value, |inst, vrs, raw| {
            let values: Vec<bool> = raw.iter().map(|&v| v != 0).collect();
            inst.set_boolean(vrs, &values)
        })
    }
}

/// `fmi2SetString`
pub unsafe fn set_string<M: Model>(
    c: sys::fmi2Component,
    vr: *const sys::fmi2ValueReference,
    nvr: usize,
    _value: *const sys::fmi2String,
) -> sys::fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2SetString", |inst| match slice(vr, nvr) {
            Some(vrs) => inst.set_string(vrs),
            None => null_argument(inst, "fmi2SetString", "vr"),
        })
    }
}

/// The snapshot behind an `fmi2FMUstate`, if it is one of ours for model `M`.
unsafe fn snapshot<'a, M: Model>(state: sys::fmi2FMUstate) -> Option<&'a mut BoxedSnapshot<M>> {
    if state.is_null() {
        return None;
    }
    // SAFETY: as for components, a non-NULL state is one this library returned.
    unsafe {
        if !Header::new::<M>(SNAPSHOT_MAGIC).is_at(state) {
            return None;
        }
        Some(&mut *state.cast::<BoxedSnapshot<M>>())
    }
}

fn new_state<M: Model>(snapshot: Snapshot<M>) -> sys::fmi2FMUstate {
    Box::into_raw(Box::new(BoxedSnapshot {
        header: Header::new::<M>(SNAPSHOT_MAGIC),
        snapshot,
    }))
    .cast::<c_void>()
}

/// `fmi2GetFMUstate`: a new state, or the state `*state` overwritten if it is one of ours.
pub unsafe fn get_fmu_state<M: Model>(
    c: sys::fmi2Component,
    state: *mut sys::fmi2FMUstate,
) -> sys::fmi2Status {
    const F: &str = "fmi2GetFMUstate";
    unsafe {
        with_instance::<M>(c, F, |inst| {
            if let Err(status) = inst.require_state_use(F) {
                return status;
            }
            if state.is_null() {
                return null_argument(inst, F, "FMUstate");
            }
            let taken = match inst.snapshot() {
                Ok(taken) => taken,
                Err(status) => return status,
            };
            if (*state).is_null() {
                *state = new_state(taken);
                return Status::Ok;
            }
            match snapshot::<M>(*state) {
                Some(existing) => {
                    existing.snapshot = taken;
                    Status::Ok
                }
                None => inst.fail(F, "*FMUstate is neither NULL nor a state of this FMU"),
            }
        })
    }
}

/// `fmi2SetFMUstate`
pub unsafe fn set_fmu_state<M: Model>(
    c: sys::fmi2Component,
    state: sys::fmi2FMUstate,
) -> sys::fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2SetFMUstate", |inst| match snapshot::<M>(state) {
            Some(saved) => inst.restore(&saved.snapshot),
            None => inst.fail(
                "fmi2SetFMUstate",
                "FMUstate is NULL or not a state of this FMU",
            ),
        })
    }
}

/// `fmi2FreeFMUstate`: frees `*state` and sets it to NULL; NULL is accepted. Allowed in
/// every phase, Fatal included, so that a master can always release its memory.
pub unsafe fn free_fmu_state<M: Model>(
    c: sys::fmi2Component,
    state: *mut sys::fmi2FMUstate,
) -> sys::fmi2Status {
    const F: &str = "fmi2FreeFMUstate";
    unsafe {
        with_instance_even_if_fatal::<M>(c, F, |inst| {
            if state.is_null() || (*state).is_null() {
                return Status::Ok;
            }
            match snapshot::<M>(*state) {
                Some(saved) => {
                    saved.header.magic = 0;
                    drop(Box::from_raw((*state).cast::<BoxedSnapshot<M>>()));
                    *state = std::ptr::null_mut();
                    Status::Ok
                }
                None => inst.fail(F, "FMUstate is not a state of this FMU"),
            }
        })
    }
}

/// `fmi2SerializedFMUstateSize`
pub unsafe fn serialized_fmu_state_size<M: Model>(
    c: sys::fmi2Component,
    state: sys::fmi2FMUstate,
    size: *mut usize,
) -> sys::fmi2Status {
    const F: &str = "fmi2SerializedFMUstateSize";
    unsafe {
        with_instance::<M>(c, F, |inst| {
            if let Err(status) = inst.require_state_use(F) {
                return status;
            }
            if size.is_null() {
                return null_argument(inst, F, "size");
            }
            match snapshot::<M>(state) {
                Some(saved) => {
                    *size = Instance::<M>::serialize(&saved.snapshot).len();
                    Status::Ok
                }
                None => inst.fail(F, "FMUstate is NULL or not a state of this FMU"),
            }
        })
    }
}

/// `fmi2SerializeFMUstate`
pub unsafe fn serialize_fmu_state<M: Model>(
    c: sys::fmi2Component,
    state: sys::fmi2FMUstate,
    bytes: *mut sys::fmi2Byte,
    size: usize,
) -> sys::fmi2Status {
    const F: &str = "fmi2SerializeFMUstate";
    unsafe {
        with_instance::<M>(c, F, |inst| {
            if let Err(status) = inst.require_state_use(F) {
                return status;
            }
            let Some(saved) = snapshot::<M>(state) else {
                return inst.fail(F, "FMUstate is NULL or not a state of this FMU");
            };
            let serialized = Instance::<M>::serialize(&saved.snapshot);
            if size < serialized.len() {
                let message = format!(
                    "the buffer holds {size} bytes, the state needs {} (see fmi2SerializedFMUstateSize)",
                    serialized.len()
                );
                return inst.fail(F, &message);
            }
            let Some(out) = slice_mut(bytes.cast::<u8>(), serialized.len()) else {
                return null_argument(inst, F, "serializedState");
            };
            out.copy_from_slice(&serialized);
            Status::Ok
        })
    }
}

/// `fmi2DeSerializeFMUstate`
pub unsafe fn deserialize_fmu_state<M: Model>(
    c: sys::fmi2Component,
    bytes: *const sys::fmi2Byte,
    size: usize,
    state: *mut sys::fmi2FMUstate,
) -> sys::fmi2Status {
    const F: &str = "fmi2DeSerializeFMUstate";
    unsafe {
        with_instance::<M>(c, F, |inst| {
            if let Err(status) = inst.require_state_use(F) {
                return status;
            }
            let (Some(input), false) = (slice(bytes.cast::<u8>(), size), state.is_null()) else {
                return null_argument(inst, F, "serializedState or FMUstate");
            };
            let restored = match Instance::<M>::deserialize(input) {
                Ok(restored) => restored,
                Err(message) => return inst.fail(F, &message),
            };
            if (*state).is_null() {
                *state = new_state(restored);
                return Status::Ok;
            }
            match snapshot::<M>(*state) {
                Some(existing) => {
                    existing.snapshot = restored;
                    Status::Ok
                }
                None => inst.fail(F, "*FMUstate is neither NULL nor a state of this FMU"),
            }
        })
    }
}

/// `fmi2DoStep`
pub unsafe fn do_step<M: Model>(
    c: sys::fmi2Component,
    current_communication_point: sys::fmi2Real,
    communication_step_size: sys::fmi2Real,
    _no_set_fmu_state_prior: sys::fmi2Boolean,
) -> sys::fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2DoStep", |inst| {
            if inst.traces_calls() {
                inst.trace(&format!(
                    "fmi2DoStep(currentCommunicationPoint={current_communication_point}, communicationStepSize={communication_step_size})"
                ));
            }
            inst.do_step(current_communication_point, communication_step_size)
        })
    }
}

/// `fmi2CancelStep`: never needed, since `fmi2DoStep` never returns `fmi2Pending`.
pub unsafe fn cancel_step<M: Model>(c: sys::fmi2Component) -> sys::fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2CancelStep", |inst| {
            inst.unsupported("fmi2CancelStep", "canRunAsynchronuously=\"false\"")
        })
    }
}

/// `fmi2GetDirectionalDerivative`
pub unsafe fn get_directional_derivative<M: Model>(c: sys::fmi2Component) -> sys::fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2GetDirectionalDerivative", |inst| {
            inst.unsupported(
                "fmi2GetDirectionalDerivative",
                "providesDirectionalDerivative=\"false\"",
            )
        })
    }
}

/// `fmi2SetRealInputDerivatives`
pub unsafe fn set_real_input_derivatives<M: Model>(c: sys::fmi2Component) -> sys::fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2SetRealInputDerivatives", |inst| {
            inst.unsupported(
                "fmi2SetRealInputDerivatives",
                "canInterpolateInputs=\"false\"",
            )
        })
    }
}

/// `fmi2GetRealOutputDerivatives`
pub unsafe fn get_real_output_derivatives<M: Model>(c: sys::fmi2Component) -> sys::fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2GetRealOutputDerivatives", |inst| {
            inst.unsupported(
                "fmi2GetRealOutputDerivatives",
                "maxOutputDerivativeOrder=\"0\"",
            )
        })
    }
}

/// `fmi2GetStatus`: `fmi2DoStepStatus` and `fmi2PendingStatus` only exist for asynchronous
/// steps, so the answer is `fmi2Discard` (status not available).
pub unsafe fn get_status<M: Model>(
    c: sys::fmi2Component,
    _kind: sys::fmi2StatusKind,
    _value: *mut sys::fmi2Status,
) -> sys::fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2GetStatus", |inst| {
            inst.status_not_available("fmi2GetStatus", "fmi2DoStepStatus")
        })
    }
}

/// `fmi2GetRealStatus`: `fmi2LastSuccessfulTime`.
pub unsafe fn get_real_status<M: Model>(
    c: sys::fmi2Component,
    kind: sys::fmi2StatusKind,
    value: *mut sys::fmi2Real,
) -> sys::fmi2Status {
    const F: &str = "fmi2GetRealStatus";
    unsafe {
        with_instance::<M>(c, F, |inst| {
            if kind != sys::fmi2StatusKind_fmi2LastSuccessfulTime {
                return inst.status_not_available(F, &format!("kind {kind}"));
            }
            if value.is_null() {
                return null_argument(inst, F, "value");
            }
            match inst.last_successful_time() {
                Ok(time) => {
                    *value = time;
                    Status::Ok
                }
                Err(status) => status,
            }
        })
    }
}

/// `fmi2GetBooleanStatus`: `fmi2Terminated`.
pub unsafe fn get_boolean_status<M: Model>(
    c: sys::fmi2Component,
    kind: sys::fmi2StatusKind,
    value: *mut sys::fmi2Boolean,
) -> sys::fmi2Status {
    const F: &str = "fmi2GetBooleanStatus";
    unsafe {
        with_instance::<M>(c, F, |inst| {
            if kind != sys::fmi2StatusKind_fmi2Terminated {
                return inst.status_not_available(F, &format!("kind {kind}"));
            }
            if value.is_null() {
                return null_argument(inst, F, "value");
            }
            match inst.terminated_status() {
                Ok(terminated) => {
                    *value = sys::fmi2Boolean::from(terminated);
                    Status::Ok
                }
                Err(status) => status,
            }
        })
    }
}

/// `fmi2GetIntegerStatus` and `fmi2GetStringStatus`: no such status exists in FMI 2.0 CS.
pub unsafe fn get_other_status<M: Model>(
    c: sys::fmi2Component,
    function: &'static str,
) -> sys::fmi2Status {
    unsafe {
        with_instance::<M>(c, function, |inst| {
            inst.status_not_available(function, "of this type")
        })
    }
}

/// Export every FMI 2.0 Co-Simulation function for one model, with the standard names.
///
/// Each exported function is checked at compile time against the function-pointer types of
/// the FMI 2.0 headers (through `fmi-sys`), so a signature can never drift from the standard.
#[macro_export]
macro_rules! export_fmi2 {
    ($model:ty) => {
        mod fmi2_exports {
            #![allow(non_snake_case, clippy::missing_safety_doc)]
            use super::*;
            use std::ffi::c_char;
            use $crate::fmi::exports as x;
            use $crate::fmi::sys;
            type M = $model;

            #[unsafe(no_mangle)]
            pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
                x::get_types_platform()
            }
            #[unsafe(no_mangle)]
            pub extern "C" fn fmi2GetVersion() -> *const c_char {
                x::get_version()
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetDebugLogging(
                c: sys::fmi2Component,
                on: sys::fmi2Boolean,
                n: usize,
                categories: *const sys::fmi2String,
            ) -> sys::fmi2Status {
                unsafe { x::set_debug_logging::<M>(c, on, n, categories) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2Instantiate(
                name: sys::fmi2String,
                fmu_type: sys::fmi2Type,
                guid: sys::fmi2String,
                resources: sys::fmi2String,
                functions: *const sys::fmi2CallbackFunctions,
                visible: sys::fmi2Boolean,
                logging_on: sys::fmi2Boolean,
            ) -> sys::fmi2Component {
                unsafe {
                    x::instantiate::<M>(
                        name, fmu_type, guid, resources, functions, visible, logging_on,
                    )
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2FreeInstance(c: sys::fmi2Component) {
                unsafe { x::free_instance::<M>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetupExperiment(
                c: sys::fmi2Component,
                tolerance_defined: sys::fmi2Boolean,
                tolerance: sys::fmi2Real,
                start: sys::fmi2Real,
                stop_defined: sys::fmi2Boolean,
                stop: sys::fmi2Real,
            ) -> sys::fmi2Status {
                unsafe {
                    x::setup_experiment::<M>(
                        c,
                        tolerance_defined,
                        tolerance,
                        start,
                        stop_defined,
                        stop,
                    )
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2EnterInitializationMode(
                c: sys::fmi2Component,
            ) -> sys::fmi2Status {
                unsafe { x::enter_initialization_mode::<M>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2ExitInitializationMode(
                c: sys::fmi2Component,
            ) -> sys::fmi2Status {
                unsafe { x::exit_initialization_mode::<M>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2Terminate(c: sys::fmi2Component) -> sys::fmi2Status {
                unsafe { x::terminate::<M>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2Reset(c: sys::fmi2Component) -> sys::fmi2Status {
                unsafe { x::reset::<M>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetReal(
                c: sys::fmi2Component,
                vr: *const sys::fmi2ValueReference,
                nvr: usize,
                value: *mut sys::fmi2Real,
            ) -> sys::fmi2Status {
                unsafe { x::get_real::<M>(c, vr, nvr, value) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetInteger(
                c: sys::fmi2Component,
                vr: *const sys::fmi2ValueReference,
                nvr: usize,
                value: *mut sys::fmi2Integer,
            ) -> sys::fmi2Status {
                unsafe { x::get_integer::<M>(c, vr, nvr, value) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetBoolean(
                c: sys::fmi2Component,
                vr: *const sys::fmi2ValueReference,
                nvr: usize,
                value: *mut sys::fmi2Boolean,
            ) -> sys::fmi2Status {
                unsafe { x::get_boolean::<M>(c, vr, nvr, value) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetString(
                c: sys::fmi2Component,
                vr: *const sys::fmi2ValueReference,
                nvr: usize,
                value: *mut sys::fmi2String,
            ) -> sys::fmi2Status {
                unsafe { x::get_string::<M>(c, vr, nvr, value) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetReal(
                c: sys::fmi2Component,
                vr: *const sys::fmi2ValueReference,
                nvr: usize,
                value: *const sys::fmi2Real,
            ) -> sys::fmi2Status {
                unsafe { x::set_real::<M>(c, vr, nvr, value) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetInteger(
                c: sys::fmi2Component,
                vr: *const sys::fmi2ValueReference,
                nvr: usize,
                value: *const sys::fmi2Integer,
            ) -> sys::fmi2Status {
                unsafe { x::set_integer::<M>(c, vr, nvr, value) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetBoolean(
                c: sys::fmi2Component,
                vr: *const sys::fmi2ValueReference,
                nvr: usize,
                value: *const sys::fmi2Boolean,
            ) -> sys::fmi2Status {
                unsafe { x::set_boolean::<M>(c, vr, nvr, value) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetString(
                c: sys::fmi2Component,
                vr: *const sys::fmi2ValueReference,
                nvr: usize,
                value: *const sys::fmi2String,
            ) -> sys::fmi2Status {
                unsafe { x::set_string::<M>(c, vr, nvr, value) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetFMUstate(
                c: sys::fmi2Component,
                state: *mut sys::fmi2FMUstate,
            ) -> sys::fmi2Status {
                unsafe { x::get_fmu_state::<M>(c, state) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetFMUstate(
                c: sys::fmi2Component,
                state: sys::fmi2FMUstate,
            ) -> sys::fmi2Status {
                unsafe { x::set_fmu_state::<M>(c, state) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2FreeFMUstate(
                c: sys::fmi2Component,
                state: *mut sys::fmi2FMUstate,
            ) -> sys::fmi2Status {
                unsafe { x::free_fmu_state::<M>(c, state) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
                c: sys::fmi2Component,
                state: sys::fmi2FMUstate,
                size: *mut usize,
            ) -> sys::fmi2Status {
                unsafe { x::serialized_fmu_state_size::<M>(c, state, size) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SerializeFMUstate(
                c: sys::fmi2Component,
                state: sys::fmi2FMUstate,
                bytes: *mut sys::fmi2Byte,
                size: usize,
            ) -> sys::fmi2Status {
                unsafe { x::serialize_fmu_state::<M>(c, state, bytes, size) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
                c: sys::fmi2Component,
                bytes: *const sys::fmi2Byte,
                size: usize,
                state: *mut sys::fmi2FMUstate,
            ) -> sys::fmi2Status {
                unsafe { x::deserialize_fmu_state::<M>(c, bytes, size, state) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
                c: sys::fmi2Component,
                _unknowns: *const sys::fmi2ValueReference,
                _n_unknowns: usize,
                _knowns: *const sys::fmi2ValueReference,
                _n_knowns: usize,
                _dv_known: *const sys::fmi2Real,
                _dv_unknown: *mut sys::fmi2Real,
            ) -> sys::fmi2Status {
                unsafe { x::get_directional_derivative::<M>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
                c: sys::fmi2Component,
                _vr: *const sys::fmi2ValueReference,
                _nvr: usize,
                _order: *const sys::fmi2Integer,
                _value: *const sys::fmi2Real,
            ) -> sys::fmi2Status {
                unsafe { x::set_real_input_derivatives::<M>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
                c: sys::fmi2Component,
                _vr: *const sys::fmi2ValueReference,
                _nvr: usize,
                _order: *const sys::fmi2Integer,
                _value: *mut sys::fmi2Real,
            ) -> sys::fmi2Status {
                unsafe { x::get_real_output_derivatives::<M>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2DoStep(
                c: sys::fmi2Component,
                t: sys::fmi2Real,
                h: sys::fmi2Real,
                no_prior: sys::fmi2Boolean,
            ) -> sys::fmi2Status {
                unsafe { x::do_step::<M>(c, t, h, no_prior) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2CancelStep(c: sys::fmi2Component) -> sys::fmi2Status {
                unsafe { x::cancel_step::<M>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetStatus(
                c: sys::fmi2Component,
                kind: sys::fmi2StatusKind,
                value: *mut sys::fmi2Status,
            ) -> sys::fmi2Status {
                unsafe { x::get_status::<M>(c, kind, value) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetRealStatus(
                c: sys::fmi2Component,
                kind: sys::fmi2StatusKind,
                value: *mut sys::fmi2Real,
            ) -> sys::fmi2Status {
                unsafe { x::get_real_status::<M>(c, kind, value) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetIntegerStatus(
                c: sys::fmi2Component,
                _kind: sys::fmi2StatusKind,
                _value: *mut sys::fmi2Integer,
            ) -> sys::fmi2Status {
                unsafe { x::get_other_status::<M>(c, "fmi2GetIntegerStatus") }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetBooleanStatus(
                c: sys::fmi2Component,
                kind: sys::fmi2StatusKind,
                value: *mut sys::fmi2Boolean,
            ) -> sys::fmi2Status {
                unsafe { x::get_boolean_status::<M>(c, kind, value) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetStringStatus(
                c: sys::fmi2Component,
                _kind: sys::fmi2StatusKind,
                _value: *mut sys::fmi2String,
            ) -> sys::fmi2Status {
                unsafe { x::get_other_status::<M>(c, "fmi2GetStringStatus") }
            }

            // The signatures above must be exactly those of the FMI 2.0 headers.
            const _: [(); 0] = {
                let _: sys::fmi2GetTypesPlatformTYPE = Some(fmi2GetTypesPlatform);
                let _: sys::fmi2GetVersionTYPE = Some(fmi2GetVersion);
                let _: sys::fmi2SetDebugLoggingTYPE = Some(fmi2SetDebugLogging);
                let _: sys::fmi2InstantiateTYPE = Some(fmi2Instantiate);
                let _: sys::fmi2FreeInstanceTYPE = Some(fmi2FreeInstance);
                let _: sys::fmi2SetupExperimentTYPE = Some(fmi2SetupExperiment);
                let _: sys::fmi2EnterInitializationModeTYPE = Some(fmi2EnterInitializationMode);
                let _: sys::fmi2ExitInitializationModeTYPE = Some(fmi2ExitInitializationMode);
                let _: sys::fmi2TerminateTYPE = Some(fmi2Terminate);
                let _: sys::fmi2ResetTYPE = Some(fmi2Reset);
                let _: sys::fmi2GetRealTYPE = Some(fmi2GetReal);
                let _: sys::fmi2GetIntegerTYPE = Some(fmi2GetInteger);
                let _: sys::fmi2GetBooleanTYPE = Some(fmi2GetBoolean);
                let _: sys::fmi2GetStringTYPE = Some(fmi2GetString);
                let _: sys::fmi2SetRealTYPE = Some(fmi2SetReal);
                let _: sys::fmi2SetIntegerTYPE = Some(fmi2SetInteger);
                let _: sys::fmi2SetBooleanTYPE = Some(fmi2SetBoolean);
                let _: sys::fmi2SetStringTYPE = Some(fmi2SetString);
                let _: sys::fmi2GetFMUstateTYPE = Some(fmi2GetFMUstate);
                let _: sys::fmi2SetFMUstateTYPE = Some(fmi2SetFMUstate);
                let _: sys::fmi2FreeFMUstateTYPE = Some(fmi2FreeFMUstate);
                let _: sys::fmi2SerializedFMUstateSizeTYPE = Some(fmi2SerializedFMUstateSize);
                let _: sys::fmi2SerializeFMUstateTYPE = Some(fmi2SerializeFMUstate);
                let _: sys::fmi2DeSerializeFMUstateTYPE = Some(fmi2DeSerializeFMUstate);
                let _: sys::fmi2GetDirectionalDerivativeTYPE = Some(fmi2GetDirectionalDerivative);
                let _: sys::fmi2SetRealInputDerivativesTYPE = Some(fmi2SetRealInputDerivatives);
                let _: sys::fmi2GetRealOutputDerivativesTYPE = Some(fmi2GetRealOutputDerivatives);
                let _: sys::fmi2DoStepTYPE = Some(fmi2DoStep);
                let _: sys::fmi2CancelStepTYPE = Some(fmi2CancelStep);
                let _: sys::fmi2GetStatusTYPE = Some(fmi2GetStatus);
                let _: sys::fmi2GetRealStatusTYPE = Some(fmi2GetRealStatus);
                let _: sys::fmi2GetIntegerStatusTYPE = Some(fmi2GetIntegerStatus);
                let _: sys::fmi2GetBooleanStatusTYPE = Some(fmi2GetBooleanStatus);
                let _: sys::fmi2GetStringStatusTYPE = Some(fmi2GetStringStatus);
                []
            };
        }
    };
}
