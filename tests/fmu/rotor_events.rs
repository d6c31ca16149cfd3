//! C131: a blade-element rotor that enters the windmill state (or stalls) during a run is reported
//! once through the FMU logger, with the category, the time and the rotor (docs/model.md §16.7),
//! the step itself succeeding, and no output turns NaN.

use crate::common;

use common::uav::*;
use common::*;
use fmi_host::{Instance, LogRecord};

/// The reports of rotor conditions in `log`: (category, time, rotor) parsed from
/// "`category`: t = `time` s, rotor `i`: …".
fn reports(log: &[LogRecord]) -> Vec<(String, f64, usize)> {
    log.iter()
        .filter_map(|r| {
            let (category, rest) = r.message.split_once(": t = ")?;
            if !category.starts_with("rotor_") {
                return None;
            }
            assert_eq!(r.category, "logStatusWarning", "{r:?}");
            let (time, rest) = rest.split_once(" s, rotor ")?;
            let (rotor, _) = rest.split_once(':')?;
            Some((
                category.to_string(),
                time.parse().ok()?,
                rotor.parse().ok()?,
            ))
        })
        .collect()
}

/// The point-mass UAV with blade-element rotors at its static state, then the rotors cut to
/// 100 rad/s at t = 0: it falls, the air comes up through the discs faster than twice their
/// (now small) hover induced velocity, and every rotor windmills (its blades stall as well). Each
/// condition of each rotor is reported once, at a communication point after the cut.
#[test]
fn c131_a_windmilling_rotor_is_reported_once_through_the_logger() {
    let fmu = uav_fmu();
    let inst = Instance::new(&fmu, "events", guid());
    assert_eq!(inst.setup(0.0, None), OK);
    assert_eq!(inst.set_integer(&[vr("rotor_model")], &[2]), OK);
    assert_eq!(inst.enter_init(), OK);
    assert_eq!(inst.exit_init(), OK, "{:?}", inst.take_log());
    // hover at the static state: neither condition
    assert!(reports(&inst.take_log()).is_empty());
    let rotors: Vec<u32> = (1..=4).map(|i| vr(&format!("rotor_speed_{i}"))).collect();
    assert_eq!(inst.set_real(&rotors, &[100.0; 4]), OK);
    let thrust: Vec<u32> = (1..=4).map(|i| vr(&format!("rotor_thrust_{i}"))).collect();
    let mut log = Vec::new();
    let h = 0.05;
    for k in 0..40 {
        let status = inst.do_step(k as f64 * h, h);
        log.extend(inst.take_log());
        assert_eq!(status, OK, "{log:?}");
        let (status, t) = inst.get_real(&thrust);
        assert_eq!(status, OK);
        assert!(t.iter().all(|v| v.is_finite()), "{t:?}");
    }
    let found = reports(&log);
    eprintln!("C131: {found:?}");
    for category in ["rotor_windmill", "rotor_stall"] {
        let mut rotors: Vec<usize> = found
            .iter()
            .filter(|(c, _, _)| c == category)
            .map(|(_, _, r)| *r)
            .collect();
        rotors.sort_unstable();
        assert_eq!(rotors, [1, 2, 3, 4], "{category} once per rotor: {found:?}");
    }
    for (_, time, _) in &found {
        // at a communication point after the cut, printed as that point (0.15, not the sum of
        // steps 0.15000000000000002)
        let k = time / h;
        assert!(*time > 0.0 && (k - k.round()).abs() < 1e-9, "{found:?}");
        assert_eq!(*time, (time * 1e6).round() / 1e6, "{found:?}");
    }
}

/// Eq (16)'s rotors never stall nor windmill: the same cut reports nothing.
#[test]
fn c131_the_paper_rotors_report_nothing() {
    let fmu = uav_fmu();
    let inst = Instance::new(&fmu, "events", guid());
    assert_eq!(inst.setup(0.0, None), OK);
    assert_eq!(inst.enter_init(), OK);
    assert_eq!(inst.exit_init(), OK);
    let rotors: Vec<u32> = (1..=4).map(|i| vr(&format!("rotor_speed_{i}"))).collect();
    assert_eq!(inst.set_real(&rotors, &[100.0; 4]), OK);
    for k in 0..40 {
        assert_eq!(inst.do_step(k as f64 * 0.05, 0.05), OK);
    }
    assert!(reports(&inst.take_log()).is_empty());
}
