//! Packaging: `hexa_airship_packaging write-descriptions DIR` writes every
//! FMI 2.0 `modelDescription.xml` as `DIR/<modelIdentifier>.xml`, every FMI
//! 3.0 one as `DIR/fmi3/<modelIdentifier>.xml`, the plant-controller
//! connections as `DIR/connections.json` and the SSP's `DIR/HexaAirship.ssd`
//! and `DIR/ambient.ssv`;
//! `hexa_airship_packaging fmus OUTDIR PLATFORM=LIBRARY...` builds
//! `OUTDIR/<modelIdentifier>.fmu` (FMI 2.0) and
//! `OUTDIR/fmi3/<modelIdentifier>.fmu` (FMI 3.0; the FMI 3.0-only ensemble
//! `HexaAirshipEnsemble` there alone), each with the given platforms' builds
//! of the cdylib (`PLATFORM` is an FMI 3.0 platform tuple of
//! [`platforms::PLATFORMS`]: `x86_64-linux=libhexa_airship.so` goes to
//! `binaries/linux64/` and `binaries/x86_64-linux/`), `modelDescription.xml`,
//! `documentation/index.html` and `documentation/model.md`, and
//! `OUTDIR/HexaAirship.ssp` (the SSD, the two FMI 2.0 FMUs of the pair and
//! the parameter set);
//! `hexa_airship_packaging bench-fmus OUTDIR PLATFORM=LIBRARY...` builds the
//! bench models' FMUs the same way (the pass-through baseline of the
//! benchmarks, `OUTDIR/HexaPassThrough.fmu` and
//! `OUTDIR/fmi3/HexaPassThrough.fmu`), kept apart from the product's
//! (`make bench-fmus` writes them to `target/fmu/bench/`).
//!
//! The archives are reproducible: entries in a fixed order, each dated at the
//! zip epoch (the `zip` crate without its clock), so the same binaries give
//! the same bytes.
#![forbid(unsafe_code)]

mod platforms;

use hexa_airship::fmi::models::connections;
use hexa_airship::fmi::{ModelDocument, bench_model_documents, fmi3_only_model_documents, model_documents, ssp};
use platforms::{Platform, PlatformBinary};
use std::io::Write;
use std::path::Path;
use std::process::ExitCode;
use zip::write::SimpleFileOptions;

/// The model description of the repository (`docs/model.md`), shipped in
/// every FMU so that the FMU documents itself.
const MODEL_DOCUMENT: &str = include_str!("../../docs/model.md");

fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The variables table of `index.html`.
fn variables_html(rows: &[[String; 6]]) -> String {
    let body: String = rows
        .iter()
        .map(|r| {
            format!(
                "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
                escape(&r[0]),
                escape(&r[1]),
                escape(&r[2]),
                escape(&r[3]),
                escape(&r[4]),
                escape(&r[5])
            )
        })
        .collect();
    format!(
        "<table border=\"1\" cellpadding=\"3\"><tr><th>name</th><th>causality</th><th>variability</th><th>unit</th><th>start</th><th>description</th></tr>\n{body}</table>"
    )
}

/// Which FMI version an archive is for.
#[derive(Clone, Copy)]
enum Version {
    Fmi2,
    Fmi3,
}

impl Version {
    fn name(self) -> &'static str {
        match self {
            Version::Fmi2 => "2.0",
            Version::Fmi3 => "3.0",
        }
    }
    /// The folder of `platform` under `binaries/`, if this version names it.
    fn folder(self, platform: &Platform) -> Option<&'static str> {
        match self {
            Version::Fmi2 => platform.fmi2,
            Version::Fmi3 => Some(platform.fmi3),
        }
    }
}

fn index_html(doc: &ModelDocument, version: Version) -> String {
    let id = doc.identifier;
    // The plant's ambient where the model has it, else the controller's assumed one.
    let has = |name: &str| doc.variables.iter().any(|v| v[0] == name);
    let start_values = if has("T_amb") {
        "{'T_amb': 303.15, 'p_amb': 90000.0}"
    } else {
        "{'T_nom': 288.15, 'p_nom': 95000.0}"
    };
    let interfaces = if doc.model_exchange {
        "co-simulation and model-exchange"
    } else {
        "co-simulation"
    };
    let example =
        format!("from fmpy import simulate_fmu\nresult = simulate_fmu('{id}.fmu', start_values={start_values})");
    format!(
        "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>{id}</title></head><body>\n<h1>{id}</h1>\n\
         <p>FMI {} {interfaces} FMU of the hexa-rotor airship of dos Santos &amp; Cunha Jr., \"Flight control of a hexa-rotor airship: \
         Uncertainty quantification for a range of temperature and pressure conditions\", ISA Transactions (2019). Equation numbers are the paper's. \
         SI units; angles in rad; ground frame z up.</p>\n<h2>Equations</h2>\n{}\n<p>The whole model, with every parameter and convention, is in <a href=\"model.md\">model.md</a> beside this page.</p>\n<h2>Example</h2>\n<pre>{}</pre>\n<h2>Variables</h2>\n{}\n</body></html>\n",
        version.name(),
        doc.equations_html,
        escape(&example),
        variables_html(&doc.variables)
    )
}

fn write(path: &Path, text: &str) -> Result<(), String> {
    if let Some(dir) = path.parent() {
        std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    }
    std::fs::write(path, text).map_err(|e| format!("{}: {e}", path.display()))?;
    println!("wrote {}", path.display());
    Ok(())
}

fn write_descriptions(dir: &Path) -> Result<(), String> {
    for doc in model_documents()?.into_iter().chain(fmi3_only_model_documents()?) {
        if let Some(fmi2_xml) = &doc.fmi2_xml {
            write(&dir.join(format!("{}.xml", doc.identifier)), fmi2_xml)?;
        }
        write(&dir.join("fmi3").join(format!("{}.xml", doc.identifier)), &doc.fmi3_xml)?;
    }
    let ssp = ssp::documents()?;
    write(&dir.join(format!("{}.ssd", ssp::SYSTEM_NAME)), &ssp.ssd)?;
    write(&dir.join("ambient.ssv"), &ssp.ssv)?;
    write_connections(dir)
}

/// `DIR/connections.json`: the plant-controller connections.
fn write_connections(dir: &Path) -> Result<(), String> {
    write(&dir.join("connections.json"), &connections::document_json()?)
}

/// A zip archive of `entries` (name, bytes) at `path`.
fn archive(path: &Path, entries: &[(String, &[u8])]) -> Result<(), String> {
    if let Some(dir) = path.parent() {
        std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    }
    let file = std::fs::File::create(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let options = SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
    for (name, data) in entries {
        zip.start_file(name.as_str(), options)
            .map_err(|e| format!("{}: {e}", path.display()))?;
        zip.write_all(data).map_err(|e| format!("{}: {e}", path.display()))?;
    }
    zip.finish().map_err(|e| format!("{}: {e}", path.display()))?;
    println!("wrote {}", path.display());
    Ok(())
}

/// The `.fmu` of one model for one FMI version, with each of `binaries`
/// whose platform the version names.
fn fmu(doc: &ModelDocument, version: Version, binaries: &[PlatformBinary], path: &Path) -> Result<(), String> {
    let id = doc.identifier;
    let xml = match version {
        Version::Fmi2 => doc
            .fmi2_xml
            .as_ref()
            .ok_or_else(|| format!("{id} has no FMI 2.0 description"))?,
        Version::Fmi3 => &doc.fmi3_xml,
    };
    let documentation = index_html(doc, version);
    let mut entries: Vec<(String, &[u8])> = vec![("modelDescription.xml".into(), xml.as_bytes())];
    for binary in binaries {
        if let Some(folder) = version.folder(binary.platform) {
            let name = format!("binaries/{folder}/{id}.{}", binary.platform.suffix);
            entries.push((name, binary.bytes.as_slice()));
        }
    }
    if entries.len() == 1 {
        return Err(format!(
            "no binary for FMI {} among the platforms given",
            version.name()
        ));
    }
    entries.push(("documentation/index.html".into(), documentation.as_bytes()));
    entries.push(("documentation/model.md".into(), MODEL_DOCUMENT.as_bytes()));
    archive(path, &entries)
}

/// `HexaAirship.ssp`: the SSD, the FMI 2.0 FMUs of the pair (already written
/// to `out`) and the parameter set.
fn ssp_archive(out: &Path) -> Result<(), String> {
    let documents = ssp::documents()?;
    let mut entries: Vec<(String, Vec<u8>)> = vec![
        ("SystemStructure.ssd".into(), documents.ssd.into_bytes()),
        (ssp::PARAMETER_SET_SOURCE.into(), documents.ssv.into_bytes()),
    ];
    for model in connections::models() {
        let path = out.join(format!("{model}.fmu"));
        let bytes = std::fs::read(&path).map_err(|e| format!("{}: {e}", path.display()))?;
        entries.push((ssp::fmu_source(model), bytes));
    }
    let borrowed: Vec<(String, &[u8])> = entries.iter().map(|(n, b)| (n.clone(), b.as_slice())).collect();
    archive(&out.join(format!("{}.ssp", ssp::SYSTEM_NAME)), &borrowed)
}

/// The FMI 2.0 and 3.0 `.fmu` of each of `documents` in `out` and `out/fmi3`.
fn model_fmus(documents: Vec<ModelDocument>, binaries: &[PlatformBinary], out: &Path) -> Result<(), String> {
    for doc in documents {
        let id = doc.identifier;
        if doc.fmi2_xml.is_some() {
            fmu(&doc, Version::Fmi2, binaries, &out.join(format!("{id}.fmu")))?;
        }
        fmu(
            &doc,
            Version::Fmi3,
            binaries,
            &out.join("fmi3").join(format!("{id}.fmu")),
        )?;
    }
    Ok(())
}

fn build_fmus(out: &Path, binaries: &[PlatformBinary]) -> Result<(), String> {
    model_fmus(model_documents()?, binaries, out)?;
    model_fmus(fmi3_only_model_documents()?, binaries, out)?;
    write_connections(out)?;
    ssp_archive(out)
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.iter().map(String::as_str).collect::<Vec<_>>().as_slice() {
        ["write-descriptions", dir] => write_descriptions(Path::new(dir)),
        ["fmus", out, binaries @ ..] => {
            platforms::binaries(binaries).and_then(|binaries| build_fmus(Path::new(out), &binaries))
        }
        ["bench-fmus", out, binaries @ ..] => platforms::binaries(binaries).and_then(|binaries| {
            bench_model_documents().and_then(|documents| model_fmus(documents, &binaries, Path::new(out)))
        }),
        _ => Err(
            "usage: hexa_airship_packaging write-descriptions DIR | fmus OUTDIR PLATFORM=LIBRARY... \
             | bench-fmus OUTDIR PLATFORM=LIBRARY..."
                .into(),
        ),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("error: {message}");
            ExitCode::FAILURE
        }
    }
}
