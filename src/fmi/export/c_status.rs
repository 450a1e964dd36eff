//! `c_status!`: a version's C status enum (`fmi2Status`,
//! `fmi3Status`) and its mapping from the version-neutral
//! [`crate::fmi::core::Status`], written once for every version.

/// Declares the C status enum `$name` with the five statuses every FMI
/// version has (values 0 to 4, each documented as `$prefix` + its C name)
/// and any further ones of that version, and maps
/// [`crate::fmi::core::Status`] onto it.
macro_rules! c_status {
    ($(#[$meta:meta])* $name:ident, $prefix:literal $(, $(#[$extra_meta:meta])* $extra:ident = $value:literal)*) => {
        $(#[$meta])*
        #[repr(C)]
        #[derive(Debug, Clone, Copy, PartialEq, Eq)]
        pub enum $name {
            #[doc = concat!($prefix, "OK")]
            Ok = 0,
            #[doc = concat!($prefix, "Warning")]
            Warning = 1,
            #[doc = concat!($prefix, "Discard")]
            Discard = 2,
            #[doc = concat!($prefix, "Error")]
            Error = 3,
            #[doc = concat!($prefix, "Fatal")]
            Fatal = 4,
            $($(#[$extra_meta])* $extra = $value,)*
        }

        impl From<$crate::fmi::core::Status> for $name {
            fn from(status: $crate::fmi::core::Status) -> Self {
                use $crate::fmi::core::Status;
                match status {
                    Status::Ok => $name::Ok,
                    Status::Warning => $name::Warning,
                    Status::Discard => $name::Discard,
                    Status::Error => $name::Error,
                    Status::Fatal => $name::Fatal,
                }
            }
        }
    };
}

pub(crate) use c_status;
