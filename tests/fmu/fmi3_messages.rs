//! Messages in the words of the API they answer (docs/model.md Appendix A.18, checks C186–C188,
//! C194): an FMI 3.0 instance refuses bad calls naming FMI 3.0 types and functions and an FMI 2.0
//! instance FMI 2.0 ones; numbers print in exponent form past 1e6 and below 1e-4; array sizes are
//! counted as FMI 3.0 counts them; each model description's log categories name its own standard.

use crate::common;
use common::uav::{guid, vr};
use common::{Instance, ERROR, OK};
use fmi_host::fmi3::{Fmu3, Instance3Handle};
use tethered_uav_fmu::variables_fmi3::{CABLE_POINTS_VR, CABLE_X_VR};

fn instance3(name: &str) -> Instance3Handle {
    let fmu = Fmu3::load(&common::library_path()).expect("the library exports FMI 3.0");
    let token = fmi_shell::fmi3::lifecycle::description::<tethered_uav_fmu::TetheredUav>().guid;
    Instance3Handle::new(&fmu, name, &token, false)
        .0
        .expect("fmi3InstantiateCoSimulation returned NULL")
}

/// Words of FMI 2.0 that an FMI 3.0 message must not use: its type names and its functions.
fn fmi2_words(message: &str) -> Vec<&'static str> {
    ["fmi2", "Real", "Integer", "fmi2DoStep"]
        .into_iter()
        .filter(|w| {
            message
                .split(|c: char| !c.is_ascii_alphanumeric())
                .any(|token| token == *w || (*w == "fmi2" && token.starts_with("fmi2")))
        })
        .collect()
}

/// Rotor speeds that hold the base case up, so that initialization succeeds.
fn runnable(i: &Instance3Handle) {
    for k in 1..=4 {
        assert_eq!(
            i.set_float64(&[vr(&format!("rotor_speed_{k}"))], &[555.0]),
            OK
        );
    }
}

/// C186: every refusal of a scripted set of bad calls on an FMI 3.0 instance (wrong types, a
/// structural parameter out of range, an output set, a fixed parameter after initialization,
/// steps too long, out of order or off the instance's time) is worded in FMI 3.0: no `Real`,
/// `Integer` or `fmi2*` word; a value reference of another type is named with its FMI 3.0 type and
/// functions. The same refusal on an FMI 2.0 instance names FMI 2.0's ("an Integer", fmi2SetReal).
#[test]
fn c186_fmi3_messages_use_fmi3_words_and_fmi2_messages_fmi2_words() {
    let i = instance3("words");
    assert_eq!(i.set_float64(&[vr("tether_model")], &[1.0]), ERROR);
    assert_eq!(i.set_int32(&[vr("wind_speed")], &[1]), ERROR);
    assert_eq!(i.set_boolean(&[vr("wind_speed")], &[1]), ERROR);
    assert_eq!(i.set_uint64(&[vr("wind_speed")], &[1]), ERROR);
    assert_eq!(i.set_uint64(&[CABLE_POINTS_VR], &[1]), ERROR);
    assert_eq!(i.set_float64(&[vr("top_tension")], &[1.0]), ERROR);
    runnable(&i);
    assert_eq!((i.enter_init(0.0, None), i.exit_init()), (OK, OK));
    assert_eq!(i.set_float64(&[vr("uav_mass")], &[2.0]), ERROR);
    assert_eq!(i.set_float64(&[vr("solver_step")], &[1e-9]), ERROR);
    assert_eq!(i.do_step(5.0, 1.0).0, ERROR);
    assert_eq!(i.do_step(0.0, 1e9).0, ERROR);
    let log = i.take_log();
    assert!(log.len() >= 10, "{log:?}");
    for record in &log {
        let words = fmi2_words(&record.message);
        assert!(
            words.is_empty(),
            "FMI 2.0 words {words:?} in: {}",
            record.message
        );
    }
    let said = |text: &str| log.iter().any(|r| r.message.contains(text));
    assert!(
        said("value reference 218 is not a Float64 variable of this FMU: it is tether_model, an Int32 (fmi3GetInt32 / fmi3SetInt32)"),
        "{log:?}"
    );
    assert!(said(
        "is not an Int32 variable of this FMU: it is wind_speed, a Float64"
    ));
    assert!(said("is not a UInt64 variable of this FMU"), "{log:?}");
    assert!(said("per DoStep call"), "{log:?}");

    let fmu = common::uav_fmu();
    let two = Instance::new(&fmu, "words2", guid());
    assert_eq!(two.set_integer(&[vr("wind_speed")], &[1]), ERROR);
    assert_eq!(two.set_real(&[vr("tether_model")], &[1.0]), ERROR);
    assert!(two.logged(
        "value reference 1 is not an Integer variable of this FMU: it is wind_speed, a Real (fmi2GetReal / fmi2SetReal)"
    ));
    assert!(two.logged("it is tether_model, an Integer (fmi2GetInteger / fmi2SetInteger)"));
    // FMI 2.0 has no UInt64: its messages never mention the FMI 3.0-only cable_points.
    assert_eq!(two.set_real(&[CABLE_POINTS_VR], &[1.0]), ERROR);
    assert!(!two.logged("cable_points"), "{:?}", two.take_log());
}

/// The longest run of decimal digits in `text`.
fn longest_digit_run(text: &str) -> usize {
    text.split(|c: char| !c.is_ascii_digit())
        .map(str::len)
        .max()
        .unwrap_or(0)
}

/// C187: numbers in messages print in exponent form past 1e6 and below 1e-4, so no number of the
/// refusals of extreme times, steps and values is spelt out digit by digit (1e300 once printed as
/// 301 digits): every digit run is shorter than 10, and the values read as they were given.
#[test]
fn c187_numbers_in_messages_use_exponents_past_1e6_and_below_1e_4() {
    let i = instance3("numbers");
    assert_eq!(
        i.set_float64(&[vr("wind_direction")], &[123456789.0]),
        ERROR
    );
    assert_eq!(i.set_float64(&[vr("relative_tolerance")], &[1e-300]), ERROR);
    runnable(&i);
    assert_eq!((i.enter_init(0.0, None), i.exit_init()), (OK, OK));
    assert_eq!(i.do_step(1e300, 1.0).0, ERROR);
    assert_eq!(i.do_step(0.0, 1e-300).0, OK);
    let log = i.take_log();
    for record in &log {
        assert!(
            longest_digit_run(&record.message) < 10,
            "a number spelt out in: {}",
            record.message
        );
    }
    let said = |text: &str| log.iter().any(|r| r.message.contains(text));
    assert!(
        said("wind_direction = 1.23456789e8 is out of range"),
        "{log:?}"
    );
    assert!(
        said("relative_tolerance = 1e-300 is out of range"),
        "{log:?}"
    );
    assert!(said(
        "currentCommunicationPoint = 1e300 s does not match the instance's time 0 s"
    ));
    assert_eq!(number_text::number(2.5e-4), "0.00025");
    assert_eq!(number_text::number(2.5e-5), "2.5e-5");
}

/// C188: fmi3SetFloat64 counts `nValues` as fmi3GetFloat64 does, every element of an array: on
/// `cable_x` (cable_points = 21) one value is refused as "hold 21 values", 21 values as setting an
/// output; a single value is "1 value".
#[test]
fn c188_array_sizes_are_stated_right() {
    let i = instance3("arrays");
    runnable(&i);
    assert_eq!((i.enter_init(0.0, None), i.exit_init()), (OK, OK));
    assert_eq!(i.set_float64(&[CABLE_X_VR], &[1.0]), ERROR);
    assert!(
        i.logged("nValues = 1, but the value references given to fmi3SetFloat64 hold 21 values"),
        "{:?}",
        i.take_log()
    );
    assert_eq!(i.set_float64(&[CABLE_X_VR], &[1.0; 21]), ERROR);
    assert!(i.logged("cable_x (value reference"), "{:?}", i.take_log());
    assert!(i.logged("cannot be set: it is an output"));
    assert_eq!(i.get_float64(&[vr("uav_x")], 3).0, ERROR);
    assert!(i.logged("hold 1 value (arrays count every element)"));
    assert!(!i.logged(" 1 values"));
    // The instance goes on.
    assert_eq!(i.do_step(0.0, 0.1).0, OK);
}

/// C194: each model description's log categories name its own standard's status values and
/// functions: fmi2Error and "every fmi2 function" in FMI 2.0, fmi3Error and fmi3 in FMI 3.0.
#[test]
fn c194_log_categories_name_their_own_standard() {
    let two = tethered_uav_fmu::tethered_uav_model_description();
    let three = tethered_uav_fmu::tethered_uav_model_description_fmi3();
    let categories = |xml: &str| -> String {
        let start = xml.find("<LogCategories>").expect("LogCategories");
        let end = xml.find("</LogCategories>").expect("</LogCategories>");
        xml[start..end].to_string()
    };
    let (two, three) = (categories(&two), categories(&three));
    assert!(
        two.contains("fmi2Error or fmi2Fatal") && !two.contains("fmi3"),
        "{two}"
    );
    assert!(three.contains("fmi3Error or fmi3Fatal"), "{three}");
    assert!(three.contains("Every fmi3 function call"), "{three}");
    assert!(!three.contains("fmi2"), "{three}");
}
