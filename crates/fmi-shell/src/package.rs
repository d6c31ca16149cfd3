//! Writes a `.fmu` archive: `modelDescription.xml`, one shared library per platform under
//! `binaries/<platform>/<modelIdentifier>.<extension>` and `documentation/index.html`, with forward
//! slashes and nothing else.
//!
//! The library built on this machine goes into this machine's platform folder ([`host_platform`]);
//! libraries built elsewhere are merged in with `--add-binary PLATFORM=PATH`, so one `.fmu` can
//! carry the Linux, Windows and macOS builds (README, "Platforms").

use crate::fmi2::model_description::model_description;
use crate::model_interface::FmuModel;
use std::io::Write;
use std::path::{Path, PathBuf};
use zip::write::SimpleFileOptions;

mod platforms;
pub use platforms::{host_platform, platform, Platform, Standard, PLATFORMS};

/// One shared library and the platform folder it goes into.
#[derive(Debug, PartialEq, Eq)]
pub struct Binary {
    /// Its platform.
    pub platform: &'static Platform,
    /// The built library.
    pub path: PathBuf,
}

impl Binary {
    /// `PLATFORM=PATH`, as `--add-binary` takes it.
    pub fn parse(text: &str) -> Result<Binary, String> {
        let (folder, path) = text
            .split_once('=')
            .filter(|(f, p)| !f.is_empty() && !p.is_empty())
            .ok_or_else(|| {
                format!("--add-binary {text}: expected PLATFORM=PATH, e.g. win64=TetheredUAV.dll")
            })?;
        Ok(Binary {
            platform: platform(folder).map_err(|e| format!("--add-binary {text}: {e}"))?,
            path: PathBuf::from(path),
        })
    }
}

/// Packages the shared libraries `binaries` (built from the crate that exports `M`, at most one per
/// platform) with `M`'s generated model description and the given documentation page into the
/// archive `output`. Each library is checked to be of its platform's binary format.
pub fn write_fmu<M: FmuModel>(
    binaries: &[Binary],
    documentation_html: &str,
    output: &Path,
) -> Result<(), String> {
    write_fmu_for::<M>(Standard::Fmi2, binaries, documentation_html, output)
}

/// [`write_fmu`] for either standard: the FMI 3.0 archive has the FMI 3.0 description
/// ([`crate::fmi3::model_description`]) and FMI 3.0 platform folders ([`Standard::folder`]).
pub fn write_fmu_for<M: FmuModel>(
    standard: Standard,
    binaries: &[Binary],
    documentation_html: &str,
    output: &Path,
) -> Result<(), String> {
    let identifier = M::info().model_identifier;
    let mut entries: Vec<(String, Vec<u8>)> = Vec::new();
    let folders: Vec<&str> = binaries
        .iter()
        .map(|b| standard.folder(b.platform))
        .collect::<Result<_, _>>()?;
    for (i, b) in binaries.iter().enumerate() {
        if folders[..i].contains(&folders[i]) {
            return Err(format!(
                "two libraries for binaries/{}: {} and {}",
                folders[i],
                binaries[..i]
                    .iter()
                    .zip(&folders)
                    .find(|(_, f)| **f == folders[i])
                    .map(|(o, _)| o)
                    .map(|o| o.path.display().to_string())
                    .unwrap_or_default(),
                b.path.display()
            ));
        }
        let bytes =
            std::fs::read(&b.path).map_err(|e| format!("cannot read {}: {e}", b.path.display()))?;
        if !b.platform.accepts(&bytes) {
            return Err(format!(
                "{} is not {}, so it cannot go into binaries/{}: give the library built for {}",
                b.path.display(),
                b.platform.format_name(),
                b.platform.folder,
                b.platform.folder
            ));
        }
        let name = format!(
            "binaries/{}/{identifier}.{}",
            folders[i], b.platform.extension
        );
        entries.push((name, bytes));
    }
    if entries.is_empty() {
        return Err("no shared library to package".to_string());
    }
    entries.insert(
        0,
        (
            "modelDescription.xml".to_string(),
            match standard {
                Standard::Fmi2 => model_description::<M>(),
                Standard::Fmi3 => crate::fmi3::model_description::model_description::<M>(),
            }
            .into_bytes(),
        ),
    );
    entries.push((
        "documentation/index.html".to_string(),
        documentation_html.as_bytes().to_vec(),
    ));
    if let Some(dir) = output.parent() {
        std::fs::create_dir_all(dir)
            .map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    }
    let file = std::fs::File::create(output)
        .map_err(|e| format!("cannot create {}: {e}", output.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let options = SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .unix_permissions(0o644);
    for (name, bytes) in &entries {
        zip.start_file(name.as_str(), options)
            .and_then(|()| zip.write_all(bytes).map_err(Into::into))
            .map_err(|e| format!("cannot write {name} into {}: {e}", output.display()))?;
    }
    zip.finish()
        .map_err(|e| format!("cannot finish {}: {e}", output.display()))?;
    Ok(())
}

/// What the packaging binary was asked: the libraries (this machine's first) and the archive.
#[derive(Debug, PartialEq, Eq)]
pub struct PackageRequest {
    /// The libraries with their platforms.
    pub binaries: Vec<Binary>,
    /// The `.fmu` to write.
    pub output: PathBuf,
}

/// Parses `<built shared library> <output .fmu> [--add-binary PLATFORM=PATH]...` (the arguments
/// after the program name); the built library goes into `host`'s folder.
pub fn parse_arguments(
    args: &[String],
    host: Result<&'static Platform, String>,
) -> Result<PackageRequest, String> {
    let mut positional = Vec::new();
    let mut binaries = Vec::new();
    let mut rest = args.iter();
    while let Some(arg) = rest.next() {
        if let Some(value) = arg.strip_prefix("--add-binary=") {
            binaries.push(Binary::parse(value)?);
        } else if arg == "--add-binary" {
            let value = rest
                .next()
                .ok_or("--add-binary needs PLATFORM=PATH, e.g. win64=TetheredUAV.dll")?;
            binaries.push(Binary::parse(value)?);
        } else if arg.starts_with("--") {
            return Err(format!("unknown option {arg}"));
        } else {
            positional.push(arg);
        }
    }
    let [library, output] = positional[..] else {
        return Err(format!(
            "expected the built library and the output .fmu, got {} argument(s)",
            positional.len()
        ));
    };
    binaries.insert(
        0,
        Binary {
            platform: host?,
            path: PathBuf::from(library),
        },
    );
    Ok(PackageRequest {
        binaries,
        output: PathBuf::from(output),
    })
}

/// The `main` of an FMU crate's packaging binary:
/// `<program> [--fmi3] <built library> <output .fmu> [--add-binary PLATFORM=PATH]...`
/// (`--fmi3`: the FMI 3.0 archive of the same library; PLATFORM is an FMI 2.0 folder name or one
/// of the ARM ones of [`PLATFORMS`]).
/// Exits 2 on a usage error and 1 when packaging fails.
pub fn package_main<M: FmuModel>(documentation_html: &str) {
    let mut args: Vec<String> = std::env::args().collect();
    let standard = match args.iter().position(|a| a == "--fmi3") {
        Some(at) => {
            args.remove(at);
            Standard::Fmi3
        }
        None => Standard::Fmi2,
    };
    let program = args.first().map(String::as_str).unwrap_or("package");
    let request = match parse_arguments(args.get(1..).unwrap_or_default(), host_platform()) {
        Ok(r) => r,
        Err(e) => {
            eprintln!(
                "{program}: {e}\nusage: {program} [--fmi3] <built shared library> <{}.fmu> \
                 [--add-binary PLATFORM=PATH]...  (PLATFORM: {})",
                M::info().model_identifier,
                PLATFORMS.map(|p| p.folder).join(", ")
            );
            std::process::exit(2);
        }
    };
    if let Err(e) = write_fmu_for::<M>(
        standard,
        &request.binaries,
        documentation_html,
        &request.output,
    ) {
        eprintln!("{program}: {e}");
        std::process::exit(1);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn args(a: &[&str]) -> Vec<String> {
        a.iter().map(|s| s.to_string()).collect()
    }

    #[test]
    fn the_built_library_goes_to_the_host_folder_and_add_binary_to_its_own() {
        let r = parse_arguments(
            &args(&["lib.so", "X.fmu", "--add-binary", "win64=x.dll"]),
            platform("linux64"),
        )
        .unwrap();
        assert_eq!(r.output, PathBuf::from("X.fmu"));
        let placed: Vec<(&str, &str)> = r
            .binaries
            .iter()
            .map(|b| (b.platform.folder, b.path.to_str().unwrap()))
            .collect();
        assert_eq!(placed, [("linux64", "lib.so"), ("win64", "x.dll")]);
        let r = parse_arguments(
            &args(&["--add-binary=darwin64=m.dylib", "lib.dll", "X.fmu"]),
            platform("win64"),
        )
        .unwrap();
        assert_eq!(r.binaries[0].platform.folder, "win64");
        assert_eq!(r.binaries[1].platform.folder, "darwin64");
    }

    #[test]
    fn bad_arguments_are_refused_with_what_to_give() {
        let host = || platform("linux64");
        let err = |a: &[&str]| parse_arguments(&args(a), host()).unwrap_err();
        assert!(err(&["lib.so"]).contains("got 1 argument"));
        assert!(err(&["lib.so", "X.fmu", "--add-binary"]).contains("PLATFORM=PATH"));
        assert!(err(&["lib.so", "X.fmu", "--add-binary", "win64"]).contains("PLATFORM=PATH"));
        let unknown = err(&["lib.so", "X.fmu", "--add-binary", "windows=x.dll"]);
        assert!(
            unknown.contains("unknown platform 'windows'") && unknown.contains("win64"),
            "{unknown}"
        );
        assert!(err(&["lib.so", "X.fmu", "--binary", "x"]).contains("unknown option --binary"));
        let no_host = parse_arguments(&args(&["a", "b"]), Err("no folder".into())).unwrap_err();
        assert_eq!(no_host, "no folder");
    }

    #[test]
    fn each_platform_accepts_only_its_own_binary_format() {
        let pe = |machine: u16| {
            let mut b = vec![0u8; 0x48];
            b[..2].copy_from_slice(b"MZ");
            b[0x3c] = 0x40;
            b[0x40..0x44].copy_from_slice(b"PE\0\0");
            b[0x44..0x46].copy_from_slice(&machine.to_le_bytes());
            b
        };
        let elf = |class: u8, machine: u16| {
            let mut b = b"\x7fELF".to_vec();
            b.extend([class, 1, 1]);
            b.resize(18, 0);
            b.extend(machine.to_le_bytes());
            b
        };
        let macho = vec![0xcf, 0xfa, 0xed, 0xfe, 7, 0, 0, 1];
        let accepted = |folder: &str, bytes: &[u8]| platform(folder).unwrap().accepts(bytes);
        assert!(accepted("linux64", &elf(2, 62)) && !accepted("linux64", &elf(1, 3)));
        assert!(
            !accepted("linux64", &elf(2, 183)),
            "an aarch64 library is no linux64 one"
        );
        assert!(accepted("linux32", &elf(1, 3)) && !accepted("linux32", &pe(0x14c)));
        assert!(accepted("win64", &pe(0x8664)) && !accepted("win64", &pe(0x14c)));
        assert!(!accepted("win64", b"MZ") && !accepted("win64", &elf(2, 62)));
        assert!(accepted("win32", &pe(0x14c)));
        assert!(accepted("darwin64", &macho) && !accepted("darwin64", &elf(2, 62)));
        assert!(accepted("aarch64-linux", &elf(2, 183)) && !accepted("aarch64-linux", &elf(2, 62)));
        let macho_arm64 = vec![0xcf, 0xfa, 0xed, 0xfe, 0x0c, 0, 0, 1];
        assert!(accepted("aarch64-darwin", &macho_arm64));
        assert!(!accepted("aarch64-darwin", &macho));
    }

    /// FMI 3.0 names its folders `<arch>-<os>` (FMI 3.0, section 2.5.1.1): the same library goes
    /// into `binaries/x86_64-linux` of the FMI 3.0 archive.
    #[test]
    fn fmi3_archives_use_the_fmi3_platform_folders() {
        let folder = |f| Standard::Fmi3.folder(platform(f).unwrap()).unwrap();
        assert_eq!(folder("linux64"), "x86_64-linux");
        assert_eq!(folder("win64"), "x86_64-windows");
        assert_eq!(folder("linux32"), "x86-linux");
        assert_eq!(folder("aarch64-linux"), "aarch64-linux");
        assert_eq!(folder("aarch64-darwin"), "aarch64-darwin");
        assert_eq!(
            Standard::Fmi2.folder(platform("linux64").unwrap()),
            Ok("linux64")
        );
        let arm = Standard::Fmi2
            .folder(platform("aarch64-linux").unwrap())
            .unwrap_err();
        assert!(
            arm.contains("no platform folder") && arm.contains("--fmi3"),
            "{arm}"
        );
    }

    #[test]
    fn this_machine_has_a_platform_folder() {
        // The project builds and tests on x86-64 Linux; on another system this names its folder.
        let host = host_platform().unwrap();
        assert_eq!(
            host.extension,
            std::env::consts::DLL_EXTENSION,
            "{}",
            host.folder
        );
    }
}
