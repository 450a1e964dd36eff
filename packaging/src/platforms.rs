//! The platforms an FMU carries a binary for, and the `PLATFORM=LIBRARY`
//! arguments that name each platform's build of the cdylib.
//!
//! FMI 3.0 names platforms `<arch>-<os>` (section 2.5.1.4 of the standard);
//! FMI 2.0 knows only `<os><bits>` (section 2.3), so a platform without an
//! FMI 2.0 name (aarch64 Linux) is shipped in the FMI 3.0 archives alone.

use std::path::Path;

/// One platform: its folder names under `binaries/` and its library suffix.
#[derive(Debug, PartialEq, Eq)]
pub struct Platform {
    /// The FMI 3.0 platform tuple, also the name used on the command line.
    pub fmi3: &'static str,
    /// The FMI 2.0 platform folder, if FMI 2.0 names the platform.
    pub fmi2: Option<&'static str>,
    /// The shared library's file suffix (`so`, `dll`).
    pub suffix: &'static str,
}

/// Every platform the project builds for (`make dist`).
pub const PLATFORMS: [Platform; 3] = [
    Platform {
        fmi3: "x86_64-linux",
        fmi2: Some("linux64"),
        suffix: "so",
    },
    Platform {
        fmi3: "x86_64-windows",
        fmi2: Some("win64"),
        suffix: "dll",
    },
    Platform {
        fmi3: "aarch64-linux",
        fmi2: None,
        suffix: "so",
    },
];

/// A platform with the bytes of its build of the cdylib.
#[derive(Debug)]
pub struct PlatformBinary {
    pub platform: &'static Platform,
    pub bytes: Vec<u8>,
}

/// The platform named `name` (its FMI 3.0 tuple).
fn platform(name: &str) -> Result<&'static Platform, String> {
    PLATFORMS.iter().find(|p| p.fmi3 == name).ok_or_else(|| {
        let known: Vec<&str> = PLATFORMS.iter().map(|p| p.fmi3).collect();
        format!("unknown platform {name:?} (known: {})", known.join(", "))
    })
}

/// `PLATFORM=LIBRARY` arguments read into binaries, each platform at most once.
pub fn binaries(arguments: &[&str]) -> Result<Vec<PlatformBinary>, String> {
    if arguments.is_empty() {
        return Err("no PLATFORM=LIBRARY argument: name at least one binary".into());
    }
    let mut binaries: Vec<PlatformBinary> = Vec::new();
    for argument in arguments {
        let (name, library) = argument
            .split_once('=')
            .ok_or_else(|| format!("{argument:?} is not PLATFORM=LIBRARY"))?;
        let platform = platform(name)?;
        if binaries.iter().any(|b| b.platform == platform) {
            return Err(format!("platform {name} named twice"));
        }
        let bytes = std::fs::read(Path::new(library))
            .map_err(|e| format!("{library}: {e} (build the cdylib for {name} first)"))?;
        binaries.push(PlatformBinary { platform, bytes });
    }
    Ok(binaries)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_fmi2_platform_name_is_one_of_the_standards() {
        // FMI 2.0 section 2.3: win32, win64, linux32, linux64, darwin32, darwin64.
        for p in PLATFORMS.iter().filter_map(|p| p.fmi2) {
            assert!(["win64", "linux64"].contains(&p), "{p}");
        }
        let names: Vec<&str> = PLATFORMS.iter().map(|p| p.fmi3).collect();
        assert_eq!(names, ["x86_64-linux", "x86_64-windows", "aarch64-linux"]);
    }

    #[test]
    fn a_malformed_unknown_or_repeated_platform_is_refused() {
        assert!(binaries(&[]).unwrap_err().contains("at least one"));
        assert!(binaries(&["x86_64-linux"]).unwrap_err().contains("PLATFORM=LIBRARY"));
        assert!(
            binaries(&["riscv64-linux=x.so"])
                .unwrap_err()
                .contains("unknown platform")
        );
        let this = std::env::current_exe().unwrap();
        let argument = format!("x86_64-linux={}", this.display());
        assert!(binaries(&[&argument, &argument]).unwrap_err().contains("twice"));
        assert_eq!(binaries(&[&argument]).unwrap().len(), 1);
    }
}
