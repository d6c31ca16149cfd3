//! The `.fmu` archive and the shared library: exactly the three entries with forward slashes, the
//! generated model description and documentation, and no dependency beyond libc, libm, libgcc_s and
//! the dynamic loader; libraries built elsewhere merged with `--add-binary PLATFORM=PATH`.

use crate::common;

use fmi_shell::FmuModel;
use std::io::Read;
use std::path::PathBuf;
use std::process::Command;
use tethered_uav_fmu::{tethered_uav_model_description, TetheredUav};

#[test]
fn fmu_archive_holds_exactly_the_three_entries() {
    let fmu = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("TetheredUAV.fmu");
    let status = Command::new(env!("CARGO_BIN_EXE_package_fmu"))
        .arg(common::library_path())
        .arg(&fmu)
        .status()
        .unwrap();
    assert!(status.success());
    let mut archive = zip::ZipArchive::new(std::fs::File::open(&fmu).unwrap()).unwrap();
    let mut names: Vec<String> = archive.file_names().map(String::from).collect();
    names.sort();
    assert_eq!(
        names,
        [
            "binaries/linux64/TetheredUAV.so",
            "documentation/index.html",
            "modelDescription.xml"
        ]
    );
    let mut read = |name: &str| {
        let mut s = Vec::new();
        archive.by_name(name).unwrap().read_to_end(&mut s).unwrap();
        s
    };
    assert_eq!(
        String::from_utf8(read("modelDescription.xml")).unwrap(),
        tethered_uav_model_description()
    );
    let html = String::from_utf8(read("documentation/index.html")).unwrap();
    for v in TetheredUav::variables() {
        assert!(
            html.contains(&format!("<code>{}</code>", v.name)),
            "{}",
            v.name
        );
    }
    assert!(html.contains("Limits"));
    assert_eq!(
        read("binaries/linux64/TetheredUAV.so"),
        std::fs::read(common::library_path()).unwrap()
    );
}

#[test]
fn shared_library_depends_only_on_libc_libm_libgcc_s_and_the_loader() {
    let out = Command::new("readelf")
        .arg("-d")
        .arg(common::library_path())
        .output()
        .expect("readelf (binutils) runs");
    assert!(out.status.success());
    let text = String::from_utf8_lossy(&out.stdout);
    let needed: Vec<&str> = text
        .lines()
        .filter(|l| l.contains("(NEEDED)"))
        .filter_map(|l| l.split('[').nth(1)?.split(']').next())
        .collect();
    assert!(needed.contains(&"libc.so.6"), "{needed:?}");
    let allowed = [
        "libc.so.6",
        "libm.so.6",
        "libgcc_s.so.1",
        "ld-linux-x86-64.so.2",
    ];
    for lib in &needed {
        assert!(
            allowed.contains(lib),
            "unexpected dependency {lib}: {needed:?}"
        );
    }
}

/// Minimal files with the headers the packager checks: an x86-64 Windows PE and a 64-bit Mach-O
/// (stand-ins for libraries built on those systems, which cannot be built here).
fn dummy_dll_and_dylib(dir: &std::path::Path) -> (PathBuf, PathBuf) {
    let mut dll = vec![0u8; 0x80];
    dll[..2].copy_from_slice(b"MZ");
    dll[0x3c] = 0x40;
    dll[0x40..0x44].copy_from_slice(b"PE\0\0");
    dll[0x44..0x46].copy_from_slice(&0x8664u16.to_le_bytes());
    let dylib = [0xcf, 0xfa, 0xed, 0xfe, 0x0c, 0, 0, 0x01, 0, 0, 0, 0];
    let (dll_path, dylib_path) = (
        dir.join("TetheredUAV.dll"),
        dir.join("libtethered_uav_fmu.dylib"),
    );
    std::fs::write(&dll_path, dll).unwrap();
    std::fs::write(&dylib_path, dylib).unwrap();
    (dll_path, dylib_path)
}

#[test]
fn add_binary_merges_libraries_built_elsewhere_into_their_platform_folders() {
    let dir = tempfile::tempdir().unwrap();
    let (dll, dylib) = dummy_dll_and_dylib(dir.path());
    let fmu = dir.path().join("TetheredUAV.fmu");
    let out = Command::new(env!("CARGO_BIN_EXE_package_fmu"))
        .arg(common::library_path())
        .arg(&fmu)
        .arg("--add-binary")
        .arg(format!("win64={}", dll.display()))
        .arg(format!("--add-binary=darwin64={}", dylib.display()))
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let mut archive = zip::ZipArchive::new(std::fs::File::open(&fmu).unwrap()).unwrap();
    let mut names: Vec<String> = archive.file_names().map(String::from).collect();
    names.sort();
    assert_eq!(
        names,
        [
            "binaries/darwin64/TetheredUAV.dylib",
            "binaries/linux64/TetheredUAV.so",
            "binaries/win64/TetheredUAV.dll",
            "documentation/index.html",
            "modelDescription.xml"
        ]
    );
    for (entry, file) in [
        ("binaries/win64/TetheredUAV.dll", dll),
        ("binaries/darwin64/TetheredUAV.dylib", dylib),
        ("binaries/linux64/TetheredUAV.so", common::library_path()),
    ] {
        let mut bytes = Vec::new();
        archive
            .by_name(entry)
            .unwrap()
            .read_to_end(&mut bytes)
            .unwrap();
        assert_eq!(bytes, std::fs::read(file).unwrap(), "{entry}");
    }
}

/// A library of the wrong format or an unknown platform is refused with what to give instead, and
/// no archive is written; given the right file, the same command works.
#[test]
fn add_binary_refuses_a_library_of_another_platform_and_an_unknown_platform() {
    let dir = tempfile::tempdir().unwrap();
    let (dll, _) = dummy_dll_and_dylib(dir.path());
    let fmu = dir.path().join("TetheredUAV.fmu");
    let package = |binary: String| {
        Command::new(env!("CARGO_BIN_EXE_package_fmu"))
            .arg(common::library_path())
            .arg(&fmu)
            .args(["--add-binary", &binary])
            .output()
            .unwrap()
    };
    // The Linux library given as the Windows one.
    let out = package(format!("win64={}", common::library_path().display()));
    assert_eq!(out.status.code(), Some(1));
    let message = String::from_utf8_lossy(&out.stderr);
    assert!(
        message.contains("is not an x86-64 Windows DLL, so it cannot go into binaries/win64"),
        "{message}"
    );
    assert!(!fmu.exists());
    let out = package(format!("windows={}", dll.display()));
    assert_eq!(out.status.code(), Some(2));
    let message = String::from_utf8_lossy(&out.stderr);
    assert!(
        message.contains("unknown platform 'windows'") && message.contains("win64"),
        "{message}"
    );
    assert!(package(format!("win64={}", dll.display())).status.success());
    assert!(fmu.exists());
}
