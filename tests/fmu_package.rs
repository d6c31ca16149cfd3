//! The `.fmu` archive and the shared library: exactly the three entries with forward slashes, the
//! generated model description and documentation, and no dependency beyond libc, libm, libgcc_s and
//! the dynamic loader.

mod common;

use std::io::Read;
use std::path::PathBuf;
use std::process::Command;
use tethered_uav_fmu::{tethered_uav_model_description, variable_table};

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
    for v in variable_table() {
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
