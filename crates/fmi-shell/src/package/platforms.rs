//! The platform folders of an archive (FMI 2.0.4 §2.3; FMI 3.0 names them by platform tuple): which folder a shared
//! library goes into in each standard, and how a library of each platform is recognized from its
//! first bytes (ELF, PE, Mach-O), so that `--add-binary` cannot put a library into the wrong folder.

/// An FMI 2.0 platform folder (FMI 2.0.4, section 2.3) and what a shared library for it looks like.
#[derive(Debug, PartialEq, Eq)]
pub struct Platform {
    /// The folder under `binaries/`.
    pub folder: &'static str,
    /// The file extension of its shared libraries.
    pub extension: &'static str,
    /// The binary format its loader reads.
    format: BinaryFormat,
}

#[derive(Debug, PartialEq, Eq)]
enum BinaryFormat {
    /// ELF of the given class (1: 32-bit, 2: 64-bit) and `e_machine` (3: x86, 62: x86-64).
    Elf(u8, u16),
    /// Windows PE (a DOS stub `MZ`, then `PE\0\0` at the offset stored at 0x3c) for the given
    /// COFF machine (0x14c: x86, 0x8664: x86-64).
    Pe(u16),
    /// Mach-O, 64-bit (x86-64 or arm64) or universal.
    MachO,
    /// Mach-O, 64-bit, for arm64 only (CPU type 0x0100000c at offset 4).
    MachOArm64,
}

/// The platforms that a `.fmu` of this shell can carry: FMI 2.0's folders, then the two ARM ones
/// that only FMI 3.0 names (named by their FMI 3.0 folder; see [`Standard::folder`]).
pub const PLATFORMS: [Platform; 7] = [
    Platform {
        folder: "linux64",
        extension: "so",
        format: BinaryFormat::Elf(2, 62),
    },
    Platform {
        folder: "linux32",
        extension: "so",
        format: BinaryFormat::Elf(1, 3),
    },
    Platform {
        folder: "win64",
        extension: "dll",
        format: BinaryFormat::Pe(0x8664),
    },
    Platform {
        folder: "win32",
        extension: "dll",
        format: BinaryFormat::Pe(0x14c),
    },
    Platform {
        folder: "darwin64",
        extension: "dylib",
        format: BinaryFormat::MachO,
    },
    Platform {
        folder: "aarch64-linux",
        extension: "so",
        format: BinaryFormat::Elf(2, 183),
    },
    Platform {
        folder: "aarch64-darwin",
        extension: "dylib",
        format: BinaryFormat::MachOArm64,
    },
];

/// Looks a platform up by its folder name.
pub fn platform(folder: &str) -> Result<&'static Platform, String> {
    PLATFORMS
        .iter()
        .find(|p| p.folder == folder)
        .ok_or_else(|| {
            let known: Vec<&str> = PLATFORMS.iter().map(|p| p.folder).collect();
            format!(
                "unknown platform '{folder}': FMI 2.0 platforms are {}",
                known.join(", ")
            )
        })
}

/// The platform folder of the machine this packager was built for: where the library built next
/// to it belongs. macOS on arm64 is `darwin64` too, as fmpy and the other FMI 2.0 tools read it.
pub fn host_platform() -> Result<&'static Platform, String> {
    let folder = match (std::env::consts::OS, std::env::consts::ARCH) {
        ("linux", "x86_64") => "linux64",
        ("linux", "x86") => "linux32",
        ("windows", "x86_64") => "win64",
        ("windows", "x86") => "win32",
        ("macos", "x86_64" | "aarch64") => "darwin64",
        (os, arch) => {
            return Err(format!(
                "FMI 2.0 has no platform folder for {arch} {os}: build on one of {} and merge this \
                 build with --add-binary only if a master there expects it",
                PLATFORMS.map(|p| p.folder).join(", ")
            ))
        }
    };
    platform(folder)
}

impl Platform {
    /// Whether `bytes` begin like a shared library of this platform (a dummy or a library of
    /// another platform would make an `.fmu` that loads nowhere).
    pub(super) fn accepts(&self, bytes: &[u8]) -> bool {
        let u16_at = |at: usize| {
            bytes
                .get(at..at + 2)
                .map(|b| u16::from_le_bytes([b[0], b[1]]))
        };
        match self.format {
            BinaryFormat::Elf(class, machine) => {
                bytes.starts_with(b"\x7fELF")
                    && bytes.get(4) == Some(&class)
                    && u16_at(18) == Some(machine)
            }
            BinaryFormat::Pe(machine) => {
                let pe = bytes
                    .get(0x3c..0x40)
                    .map(|b| u32::from_le_bytes([b[0], b[1], b[2], b[3]]) as usize);
                bytes.starts_with(b"MZ")
                    && pe.is_some_and(|o| {
                        bytes.get(o..o + 4) == Some(b"PE\0\0") && u16_at(o + 4) == Some(machine)
                    })
            }
            BinaryFormat::MachO => [
                [0xcf, 0xfa, 0xed, 0xfe], // 64-bit, little-endian
                [0xca, 0xfe, 0xba, 0xbe], // universal (fat)
            ]
            .iter()
            .any(|magic| bytes.starts_with(magic)),
            BinaryFormat::MachOArm64 => {
                bytes.starts_with(&[0xcf, 0xfa, 0xed, 0xfe])
                    && bytes.get(4..8) == Some(&0x0100_000c_u32.to_le_bytes()[..])
            }
        }
    }

    pub(super) fn format_name(&self) -> &'static str {
        match self.format {
            BinaryFormat::Elf(1, _) => "an x86 ELF shared library",
            BinaryFormat::Elf(_, 183) => "an aarch64 ELF shared library",
            BinaryFormat::Elf(..) => "an x86-64 ELF shared library",
            BinaryFormat::Pe(0x14c) => "an x86 Windows DLL",
            BinaryFormat::Pe(_) => "an x86-64 Windows DLL",
            BinaryFormat::MachO => "a 64-bit or universal Mach-O dylib",
            BinaryFormat::MachOArm64 => "an arm64 Mach-O dylib",
        }
    }
}

/// Which standard an archive is written for: its `modelDescription.xml` and platform folders.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Standard {
    /// FMI 2.0: `binaries/linux64`, `win64`, ….
    Fmi2,
    /// FMI 3.0: `binaries/x86_64-linux`, `x86_64-windows`, … (the same shared library, which
    /// exports both APIs).
    Fmi3,
}

impl Standard {
    /// The folder under `binaries/` for `platform` (named by its FMI 2.0 folder) in this standard.
    /// FMI 2.0's `darwin64` becomes `aarch64-darwin` on an arm64 Mac, `x86_64-darwin` elsewhere.
    /// The ARM platforms have no FMI 2.0 folder: fmpy, for one, reads `linux64` on aarch64 Linux
    /// too, so an ARM library there would shadow nothing but break the x86-64 one's place.
    pub fn folder(self, platform: &Platform) -> Result<&'static str, String> {
        Ok(match (self, platform.folder) {
            (Standard::Fmi2, folder @ ("aarch64-linux" | "aarch64-darwin")) => {
                return Err(format!(
                    "FMI 2.0 has no platform folder for {folder}: put it into the FMI 3.0 archive \
                     (--fmi3), or for macOS into darwin64 as a universal (x86-64 + arm64) dylib"
                ))
            }
            (Standard::Fmi2, folder) => folder,
            (Standard::Fmi3, "linux64") => "x86_64-linux",
            (Standard::Fmi3, "linux32") => "x86-linux",
            (Standard::Fmi3, "win64") => "x86_64-windows",
            (Standard::Fmi3, "win32") => "x86-windows",
            (Standard::Fmi3, folder @ ("aarch64-linux" | "aarch64-darwin")) => folder,
            (Standard::Fmi3, _) if std::env::consts::ARCH == "aarch64" => "aarch64-darwin",
            (Standard::Fmi3, _) => "x86_64-darwin",
        })
    }
}
