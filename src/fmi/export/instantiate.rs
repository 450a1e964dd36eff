//! Instantiation and freeing, whatever the version: the instance name and
//! the identity (GUID, instantiation token) checked once, the model found by
//! its identity through the registry, and its session behind a [`Handle`].

use super::c_abi::text;
use super::handle::Handle;
use super::owned_states::OwnedStates;
use super::panic_guard::install_panic_hook;
use super::version::Version;
use crate::fmi::core::{Category, ExportedModel, Instance, Logger, Session, Status};
use crate::fmi::models::registry::Visitor;
use std::ffi::{c_char, c_void};
use std::marker::PhantomData;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::Arc;

/// What an instantiation function asks for.
pub(crate) struct Request {
    /// The function's name, for messages.
    pub(crate) function: &'static str,
    /// The `instanceName` argument, `None` if it was null.
    pub(crate) name: Option<String>,
    /// The identity argument (`fmuGUID`, `instantiationToken`): null or NUL-terminated.
    pub(crate) identity: *const c_char,
    /// The instance is for model exchange (else co-simulation).
    pub(crate) model_exchange: bool,
    /// Why the version refuses the other arguments, if it does.
    pub(crate) refusal: Option<String>,
    /// The logger of the instance (already the host's callback).
    pub(crate) logger: Logger,
}

/// Finds the model whose identity is `identity` and instantiates it.
struct Finder<V: Version> {
    identity: String,
    function: &'static str,
    /// Models visited so far: the next one's index.
    visited: usize,
    model_exchange: bool,
    logger: Option<Logger>,
    found: Option<(Box<dyn Instance>, V::TableFacts)>,
    problems: Vec<String>,
    version: PhantomData<V>,
}

impl<V: Version> Visitor for Finder<V> {
    fn visit<M: ExportedModel>(&mut self) {
        let index = self.visited;
        self.visited += 1;
        if self.logger.is_none() {
            return;
        }
        match V::identifies::<M>(index, &self.identity) {
            Ok(true) => {}
            Ok(false) => return,
            Err(message) => return self.problems.push(format!("{}: {message}", M::IDENTIFIER)),
        }
        let table = match M::build_table() {
            Ok(table) => table,
            Err(message) => return self.problems.push(format!("{}: {message}", M::IDENTIFIER)),
        };
        let facts = V::table_facts(&table);
        let Some(logger) = self.logger.take() else { return };
        match Session::<M>::new(Arc::new(table), logger) {
            Ok(mut session) => {
                if self.model_exchange && session.model_exchange().is_none() {
                    session.logger().log(
                        Status::Error,
                        Category::Error,
                        &format!(
                            "{}: {} supports co-simulation only{}",
                            self.function,
                            M::IDENTIFIER,
                            V::CO_SIMULATION_ONLY_HINT
                        ),
                    );
                } else {
                    self.found = Some((Box::new(session), facts));
                }
            }
            Err((logger, message)) => logger.log(
                Status::Error,
                Category::Error,
                &format!("{}: {}: {message}", self.function, M::IDENTIFIER),
            ),
        }
    }
}

/// Why `name` is no usable instance name, if it is not: FMI asks for a
/// non-empty one, and a blank one names nothing in a log.
fn unusable(name: &str) -> Option<&'static str> {
    if name.is_empty() {
        Some("instanceName is empty")
    } else if name.trim().is_empty() {
        Some("instanceName is blank (white space only)")
    } else {
        None
    }
}

/// Instantiates the model the request's identity names, or returns null
/// with a logged reason. The checks run in the order of the arguments:
/// `instanceName`, then the version's own (`refusal`), then the identity.
///
/// # Safety
/// `request.identity` is null or NUL-terminated.
pub(crate) unsafe fn instantiate<V: Version>(request: Request, extension: V::Extension) -> *mut c_void {
    install_panic_hook();
    let result = catch_unwind(AssertUnwindSafe(|| {
        let Request {
            function,
            name,
            identity,
            model_exchange,
            refusal,
            logger,
        } = request;
        let refuse = |logger: &Logger, message: &str| {
            logger.log(Status::Error, Category::Error, &format!("{function}: {message}"));
            std::ptr::null_mut()
        };
        match name.as_deref().map(unusable) {
            None => return refuse(&logger, "instanceName is a null pointer"),
            Some(Some(why)) => return refuse(&logger, why),
            Some(None) => {}
        }
        if let Some(message) = refusal {
            return refuse(&logger, &message);
        }
        // SAFETY: null or NUL-terminated by the contract.
        let Some(identity) = (unsafe { text(identity) }) else {
            return refuse(&logger, &format!("{} is a null pointer", V::IDENTITY_ARGUMENT));
        };
        let mut finder = Finder::<V> {
            identity,
            function,
            visited: 0,
            model_exchange,
            logger: Some(logger),
            found: None,
            problems: Vec::new(),
            version: PhantomData,
        };
        V::for_each_model(&mut finder);
        match (finder.found, finder.logger) {
            (Some((inner, facts)), _) => Box::into_raw(Box::new(Handle::<V> {
                inner,
                strings: Vec::new(),
                states: OwnedStates::default(),
                model_exchange,
                facts,
                extension,
            })) as *mut c_void,
            (None, Some(logger)) => {
                let mut message = format!(
                    "{} {} matches none of this binary's models (is the modelDescription.xml from another build?)",
                    V::IDENTITY,
                    finder.identity
                );
                if !finder.problems.is_empty() {
                    message.push_str(&format!("; {}", finder.problems.join("; ")));
                }
                refuse(&logger, &message)
            }
            // The model was found but could not be built (logged).
            (None, None) => std::ptr::null_mut(),
        }
    }));
    result.unwrap_or(std::ptr::null_mut())
}

/// Frees the instance behind `c` (null: nothing to free), with the FMU
/// states it still holds.
///
/// # Safety
/// `c` is null or a live pointer from [`instantiate`] of version `V`, not
/// used by another thread; it is invalid afterwards.
pub(crate) unsafe fn free<V: Version>(c: *mut c_void) {
    if c.is_null() {
        return;
    }
    let _ = catch_unwind(|| {
        // SAFETY: created by Box::into_raw in `instantiate`, freed once.
        drop(unsafe { Box::from_raw(c as *mut Handle<V>) });
    });
}
