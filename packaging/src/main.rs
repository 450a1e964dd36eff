//! Packaging: `hexa_airship_packaging write-descriptions DIR` writes every
//! `modelDescription.xml` as `DIR/<modelIdentifier>.xml`;
//! `hexa_airship_packaging fmus LIBRARY OUTDIR` builds
//! `OUTDIR/<modelIdentifier>.fmu` with `binaries/linux64/<modelIdentifier>.so`
//! (a copy of LIBRARY), `modelDescription.xml` and `documentation/index.html`.

use hexa_airship::fmi::{documentation_fragments, model_descriptions};
use std::io::Write;
use std::path::Path;
use std::process::ExitCode;
use zip::write::SimpleFileOptions;

fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The variables table of `index.html`, read from the model description itself.
fn variables_html(xml: &str) -> String {
    let mut rows = String::new();
    for chunk in xml.split("<ScalarVariable ").skip(1) {
        let attr = |name: &str| {
            chunk
                .split(&format!(" {name}=\""))
                .nth(1)
                .or_else(|| chunk.strip_prefix(&format!("{name}=\"")))
                .and_then(|rest| rest.split('"').next())
                .unwrap_or("")
                .to_owned()
        };
        rows.push_str(&format!(
            "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            attr("name"),
            attr("causality"),
            attr("variability"),
            attr("unit"),
            attr("start"),
            attr("description")
        ));
    }
    format!(
        "<table border=\"1\" cellpadding=\"3\"><tr><th>name</th><th>causality</th><th>variability</th><th>unit</th><th>start</th><th>description</th></tr>\n{rows}</table>"
    )
}

fn index_html(id: &str, xml: &str, fragment: &str) -> String {
    format!(
        "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>{id}</title></head><body>\n<h1>{id}</h1>\n\
         <p>FMI 2.0 co-simulation FMU of the hexa-rotor airship of dos Santos &amp; Cunha Jr., \"Flight control of a hexa-rotor airship: \
         Uncertainty quantification for a range of temperature and pressure conditions\", ISA Transactions (2019). Equation numbers are the paper's. \
         SI units; angles in rad; ground frame z up.</p>\n<h2>Equations</h2>\n{fragment}\n\
         <h2>Example</h2>\n<pre>{}</pre>\n<h2>Variables</h2>\n{}\n</body></html>\n",
        escape(&format!(
            "from fmpy import simulate_fmu\nresult = simulate_fmu('{id}.fmu', start_values={{'T_amb': 303.15, 'p_amb': 90000.0}})\nprint(result['time'][-1], result['r[3]'][-1] if 'r[3]' in result.dtype.names else '')"
        )),
        variables_html(xml)
    )
}

fn write_descriptions(dir: &Path) -> Result<(), String> {
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    for (id, xml) in model_descriptions() {
        let path = dir.join(format!("{id}.xml"));
        std::fs::write(&path, xml).map_err(|e| format!("{}: {e}", path.display()))?;
        println!("wrote {}", path.display());
    }
    Ok(())
}

fn build_fmus(library: &Path, out: &Path) -> Result<(), String> {
    let binary = std::fs::read(library).map_err(|e| format!("{}: {e} (build the cdylib first)", library.display()))?;
    std::fs::create_dir_all(out).map_err(|e| format!("{}: {e}", out.display()))?;
    let docs = documentation_fragments();
    for (id, xml) in model_descriptions() {
        let path = out.join(format!("{id}.fmu"));
        let file = std::fs::File::create(&path).map_err(|e| format!("{}: {e}", path.display()))?;
        let mut zip = zip::ZipWriter::new(file);
        let options = SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
        let fragment = docs.iter().find(|(d, _)| *d == id).map_or("", |(_, f)| f);
        let documentation = index_html(id, &xml, fragment);
        let entries: [(String, &[u8]); 3] = [
            ("modelDescription.xml".into(), xml.as_bytes()),
            (format!("binaries/linux64/{id}.so"), &binary),
            ("documentation/index.html".into(), documentation.as_bytes()),
        ];
        for (name, data) in entries {
            zip.start_file(name.as_str(), options)
                .map_err(|e| format!("{}: {e}", path.display()))?;
            zip.write_all(data).map_err(|e| format!("{}: {e}", path.display()))?;
        }
        zip.finish().map_err(|e| format!("{}: {e}", path.display()))?;
        println!("wrote {}", path.display());
    }
    Ok(())
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.iter().map(String::as_str).collect::<Vec<_>>().as_slice() {
        ["write-descriptions", dir] => write_descriptions(Path::new(dir)),
        ["fmus", library, out] => build_fmus(Path::new(library), Path::new(out)),
        _ => Err("usage: hexa_airship_packaging write-descriptions DIR | fmus LIBRARY OUTDIR".into()),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("error: {message}");
            ExitCode::FAILURE
        }
    }
}
