//! Content hashes: FNV-1a, for the FMU state checksum and for the identity of
//! a model description (its GUID / instantiation token), which is the hash of
//! the rendered XML itself, so that any change of the file changes it.
//! The instantiation functions compare a master's GUID with a copy kept per
//! model after its first use ([`super::identity_cache`]), the same value.

/// FNV-1a, 64 bit.
pub fn fnv1a64(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325u64, |h, &b| {
        (h ^ b as u64).wrapping_mul(0x0100_0000_01b3)
    })
}

/// The placeholder a model-description writer puts where the GUID goes;
/// [`stamp_guid`] hashes the text with it and puts the GUID in its place.
pub const GUID_PLACEHOLDER: &str = "{00000000-0000-0000-0000-000000000000}";

/// A UUID-shaped identity of `text`: two FNV-1a 64 hashes (of the text, and
/// of the text behind a salt), as 32 hex digits in UUID groups.
pub fn guid_of(text: &str) -> String {
    let a = fnv1a64(text.as_bytes());
    let b = fnv1a64(format!("hexa-airship:{text}").as_bytes());
    let hex = format!("{a:016x}{b:016x}");
    format!(
        "{{{}-{}-{}-{}-{}}}",
        &hex[0..8],
        &hex[8..12],
        &hex[12..16],
        &hex[16..20],
        &hex[20..32]
    )
}

/// Replaces the one [`GUID_PLACEHOLDER`] in `xml` by the GUID of `xml` (as
/// written with the placeholder). Returns `(xml, guid)`.
pub fn stamp_guid(xml: &str) -> Result<(String, String), String> {
    if xml.matches(GUID_PLACEHOLDER).count() != 1 {
        return Err("the model description must hold the GUID placeholder exactly once".into());
    }
    let guid = guid_of(xml);
    Ok((xml.replace(GUID_PLACEHOLDER, &guid), guid))
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn the_guid_changes_with_any_byte_of_the_description() {
        let a = format!("<fmi guid=\"{GUID_PLACEHOLDER}\" unit=\"m\"/>");
        let b = format!("<fmi guid=\"{GUID_PLACEHOLDER}\" unit=\"s\"/>");
        let (xa, ga) = stamp_guid(&a).unwrap();
        let (_, gb) = stamp_guid(&b).unwrap();
        assert_ne!(ga, gb);
        assert_eq!(stamp_guid(&a).unwrap().1, ga, "stable");
        assert!(xa.contains(&ga) && !xa.contains(GUID_PLACEHOLDER));
        assert_eq!(ga.len(), 38);
        assert!(stamp_guid("<fmi/>").is_err());
    }
}
