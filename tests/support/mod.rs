//! What the session tests share: a version-neutral session of a model whose
//! log messages are kept, and a variable's value reference by name.

use hexa_airship::fmi::core::{LogSink, Logger, Model, Session};
use std::sync::{Arc, Mutex};

/// The messages a session logged, in order.
pub type Messages = Arc<Mutex<Vec<String>>>;

/// A session of `M` in the Instantiated state, logging into the returned messages.
pub fn session<M: Model>() -> (Session<M>, Messages) {
    let messages = Messages::default();
    let seen = Arc::clone(&messages);
    let sink: LogSink = Box::new(move |_, _, m| seen.lock().unwrap().push(m.to_owned()));
    let table = Arc::new(M::build_table().unwrap());
    let session = Session::<M>::new(table, Logger::new(Some(sink))).unwrap_or_else(|(_, m)| panic!("{m}"));
    (session, messages)
}

/// The value reference of the variable `name` of the session's model.
pub fn vr<M: Model>(s: &Session<M>, name: &str) -> u32 {
    s.table().value_reference(name).unwrap()
}
