//! Packages the built shared libraries into `.fmu` archives.
//!
//! ```text
//! fmu-pack [--lib-dir DIR] [--out DIR] [--all | --test-models]
//!                                           write DIR/<Model>.fmu for every shipped model
//!                                           (--all: the test models too; --test-models: only
//!                                           the test models, for the Python tests)
//! fmu-pack --model-descriptions DIR         write DIR/<Model>.xml (the committed copies)
//! fmu-pack --presets DIR                    write DIR/paper_preset.json, the paper's controller gains
//! ```
//!
//! `--lib-dir` is where Cargo put the `.so` files (default: `target/release` of the
//! workspace, or of `$CARGO_TARGET_DIR`).

use std::fs::File;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use ndosmc::fmi::docs::index_html;
use ndosmc::models::{self, Fmu, MODELS};
use zip::write::SimpleFileOptions;

fn write_fmu(source: &Fmu, lib_dir: &Path, out_dir: &Path) -> Result<PathBuf, String> {
    let library_path = lib_dir.join(format!("lib{}.so", source.library_crate));
    let library = std::fs::read(&library_path).map_err(|e| {
        format!(
            "cannot read {}: {e} (build it first: cargo build --release --workspace)",
            library_path.display()
        )
    })?;
    let fmu_path = out_dir.join(format!("{}.fmu", source.info.identifier));
    let file = File::create(&fmu_path)
        .map_err(|e| format!("cannot create {}: {e}", fmu_path.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let options = SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .unix_permissions(0o644);
    let html = index_html(source.info, source.guid, source.notes_html);
    let entries: [(String, &[u8]); 3] = [
        (
            "modelDescription.xml".into(),
            source.model_description.as_bytes(),
        ),
        (
            format!("binaries/linux64/{}.so", source.info.identifier),
            &library,
        ),
        ("documentation/index.html".into(), html.as_bytes()),
    ];
    for (name, bytes) in entries {
        zip.start_file(name.as_str(), options)
            .and_then(|()| zip.write_all(bytes).map_err(Into::into))
            .map_err(|e| format!("cannot write {name} into {}: {e}", fmu_path.display()))?;
    }
    zip.finish()
        .map_err(|e| format!("cannot finish {}: {e}", fmu_path.display()))?;
    Ok(fmu_path)
}

fn default_lib_dir() -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("target"))
        .join("release")
}

fn run(args: &[String]) -> Result<(), String> {
    let mut lib_dir = default_lib_dir();
    let mut out_dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("dist");
    let mut descriptions_dir = None;
    let mut presets_dir = None;
    let mut all = false;
    let mut tests_only = false;
    let mut rest = args.iter();
    while let Some(flag) = rest.next() {
        let mut value = || {
            rest.next()
                .map(PathBuf::from)
                .ok_or_else(|| format!("{flag} needs a value"))
        };
        match flag.as_str() {
            "--lib-dir" => lib_dir = value()?,
            "--out" => out_dir = value()?,
            "--model-descriptions" => descriptions_dir = Some(value()?),
            "--presets" => presets_dir = Some(value()?),
            "--all" => all = true,
            "--test-models" => tests_only = true,
            "-h" | "--help" => {
                println!(
                    "fmu-pack [--lib-dir DIR] [--out DIR] [--all | --test-models] | fmu-pack --model-descriptions DIR | fmu-pack --presets DIR"
                );
                return Ok(());
            }
            other => return Err(format!("unknown argument {other}")),
        }
    }
    if let Some(dir) = presets_dir {
        std::fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
        let path = dir.join("paper_preset.json");
        let json = models::ControllerFmu::preset_json(&ndosmc::control::ControllerConfig::paper());
        std::fs::write(&path, json).map_err(|e| format!("{}: {e}", path.display()))?;
        println!("wrote {}", path.display());
        return Ok(());
    }
    if let Some(dir) = descriptions_dir {
        std::fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
        for source in MODELS {
            let path = dir.join(format!("{}.xml", source.info.identifier));
            std::fs::write(&path, source.model_description)
                .map_err(|e| format!("{}: {e}", path.display()))?;
            println!("wrote {}", path.display());
        }
        return Ok(());
    }
    std::fs::create_dir_all(&out_dir).map_err(|e| format!("{}: {e}", out_dir.display()))?;
    if all && tests_only {
        return Err("--all and --test-models exclude each other".into());
    }
    let wanted = |m: &&Fmu| {
        if tests_only {
            !m.shipped
        } else {
            m.shipped || all
        }
    };
    for source in MODELS.iter().filter(wanted) {
        let path = write_fmu(source, &lib_dir, &out_dir)?;
        println!("wrote {}", path.display());
    }
    Ok(())
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match run(&args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("fmu-pack: {message}");
            ExitCode::FAILURE
        }
    }
}
