//! The serialized FMU state as a master sees it, to alter it on purpose:
//! `b"HXAS"`, format version (u32 LE), model-key length (u32 LE), model key,
//! payload length (u64 LE), JSON payload, FNV-1a 64 of everything before (u64 LE).
//! A mutation either leaves the checksum stale (the decoder must see the
//! corruption) or recomputes it (the decoder must check the contents).

use super::ops::Mutation;
use hexa_airship::fmi::core::hash::fnv1a64;

/// Where the JSON payload lies in a well-formed blob.
pub fn payload_range(bytes: &[u8]) -> Option<std::ops::Range<usize>> {
    let key_len = u32::from_le_bytes(bytes.get(8..12)?.try_into().ok()?) as usize;
    let len_at = 12usize.checked_add(key_len)?;
    let payload_len = u64::from_le_bytes(bytes.get(len_at..len_at + 8)?.try_into().ok()?) as usize;
    let start = len_at + 8;
    let end = start.checked_add(payload_len)?;
    (end + 8 == bytes.len()).then_some(start..end)
}

/// The JSON payload of a well-formed blob.
pub fn payload(bytes: &[u8]) -> Option<serde_json::Value> {
    serde_json::from_slice(&bytes[payload_range(bytes)?]).ok()
}

/// Recomputes the checksum (the last 8 bytes) of `bytes`.
pub fn rehash(bytes: &mut [u8]) {
    if bytes.len() >= 8 {
        let body = bytes.len() - 8;
        let checksum = fnv1a64(&bytes[..body]);
        bytes[body..].copy_from_slice(&checksum.to_le_bytes());
    }
}

/// `bytes` with its payload replaced by `payload` (length and checksum rewritten).
fn with_payload(bytes: &[u8], payload: &serde_json::Value) -> Option<Vec<u8>> {
    let range = payload_range(bytes)?;
    let text = serde_json::to_vec(payload).ok()?;
    let mut out = bytes[..range.start - 8].to_vec();
    out.extend_from_slice(&(text.len() as u64).to_le_bytes());
    out.extend_from_slice(&text);
    out.extend_from_slice(&[0; 8]);
    rehash(&mut out);
    Some(out)
}

/// Values a number of a saved state is replaced by: huge, tiny, zero,
/// negative, denormal.
const NUMBERS: [f64; 10] = [1e308, -1e308, 0.0, -1.0, 5e-324, 1e-300, 1e9, -0.0, 2.0, 1e6];

/// Machine states a saved state may name, of both interfaces, and a bad one.
const MACHINE_STATES: [&str; 9] = [
    "Instantiated",
    "InitializationMode",
    "EventMode",
    "ContinuousTimeMode",
    "StepMode",
    "StepFailed",
    "Terminated",
    "Error",
    "Bogus",
];

fn count_numbers(value: &serde_json::Value) -> usize {
    match value {
        serde_json::Value::Number(_) => 1,
        serde_json::Value::Array(items) => items.iter().map(count_numbers).sum(),
        serde_json::Value::Object(map) => map.values().map(count_numbers).sum(),
        _ => 0,
    }
}

/// Replaces the `n`-th number (depth first) of `value` by `x`; true once done.
fn replace_nth(value: &mut serde_json::Value, n: &mut usize, x: f64) -> bool {
    match value {
        serde_json::Value::Number(_) => {
            if *n == 0 {
                if let Some(number) = serde_json::Number::from_f64(x) {
                    *value = serde_json::Value::Number(number);
                }
                return true;
            }
            *n -= 1;
            false
        }
        serde_json::Value::Array(items) => items.iter_mut().any(|v| replace_nth(v, n, x)),
        serde_json::Value::Object(map) => map.values_mut().any(|v| replace_nth(v, n, x)),
        _ => false,
    }
}

/// Replaces the k-th number (depth first, mod their count) of `value`.
fn replace_number(value: &mut serde_json::Value, k: usize, x: f64) {
    let count = count_numbers(value);
    if count > 0 {
        replace_nth(value, &mut (k % count), x);
    }
}

/// `blob` altered by `mutation`.
pub fn mutate(blob: &[u8], mutation: Mutation) -> Vec<u8> {
    let bits = blob.len() * 8;
    match mutation {
        Mutation::None => blob.to_vec(),
        Mutation::Truncate(k) => blob[..blob.len() * k as usize / 256].to_vec(),
        Mutation::Flip(at) | Mutation::FlipRehash(at) => {
            let mut out = blob.to_vec();
            if bits > 0 {
                let bit = at as usize % bits;
                out[bit / 8] ^= 1 << (bit % 8);
                if matches!(mutation, Mutation::FlipRehash(_)) {
                    rehash(&mut out);
                }
            }
            out
        }
        Mutation::Number(k, which) => match payload(blob) {
            Some(mut json) => {
                replace_number(&mut json, k as usize, NUMBERS[which as usize % NUMBERS.len()]);
                with_payload(blob, &json).unwrap_or_else(|| blob.to_vec())
            }
            None => blob.to_vec(),
        },
        Mutation::MachineState(which) => match payload(blob) {
            Some(mut json) => {
                if let Some(map) = json.as_object_mut() {
                    let name = MACHINE_STATES[which as usize % MACHINE_STATES.len()];
                    map.insert("state".into(), serde_json::Value::String(name.into()));
                }
                with_payload(blob, &json).unwrap_or_else(|| blob.to_vec())
            }
            None => blob.to_vec(),
        },
        Mutation::Garbage(k) => {
            let mut out: Vec<u8> = (0..k as usize).map(|i| (i as u8).wrapping_mul(167) ^ k).collect();
            if k % 2 == 0 && out.len() >= 4 {
                out[..4].copy_from_slice(b"HXAS");
            }
            out
        }
    }
}

/// True if the mutation leaves a checksum that matches (the decoder then has
/// only the contents to go by).
pub fn keeps_checksum(mutation: Mutation) -> bool {
    matches!(
        mutation,
        Mutation::None | Mutation::FlipRehash(_) | Mutation::Number(..) | Mutation::MachineState(_)
    )
}
