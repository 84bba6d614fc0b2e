//! `illum formfactor`: one JSON object with the form factor against Howell's closed form;
//! bad patches exit 2 with one line.

use crate::run::{illum, one_json};

#[test]
fn unit_cube_faces_by_every_method() {
    // Opposite faces of a unit cube: 0.199825 (Howell C-11).
    let (from, to) = ("0,0,0;1,0,0;0,1,0", "0,0,1;0,1,0;1,0,0");
    let a = one_json(&illum(&[
        "formfactor",
        "--from",
        from,
        "--to",
        to,
        "--method",
        "analytic",
        "--json",
    ]));
    assert!((a["form_factor"].as_f64().unwrap() - 0.199825).abs() < 1e-6);
    assert!(a["seconds"].as_f64().unwrap() >= 0.0);
    let h = one_json(&illum(&[
        "formfactor",
        "--from",
        from,
        "--to",
        to,
        "--method",
        "hemicube",
        "--resolution",
        "128",
        "--hemicubes",
        "8",
        "--json",
    ]));
    assert!(
        (h["form_factor"].as_f64().unwrap() - 0.199825).abs() < 2e-3,
        "{h}"
    );
    let m = one_json(&illum(&[
        "formfactor",
        "--from",
        from,
        "--to",
        to,
        "--method",
        "montecarlo",
        "--samples",
        "20000",
        "--seed",
        "3",
        "--json",
    ]));
    assert!(
        (m["form_factor"].as_f64().unwrap() - 0.199825).abs()
            < 4.0 * m["standard_error"].as_f64().unwrap()
    );
}

#[test]
fn bad_patches_exit_2() {
    for args in [
        vec![
            "formfactor",
            "--from",
            "0,0,0;1,0,0",
            "--to",
            "0,0,1;0,1,0;1,0,0",
        ],
        vec![
            "formfactor",
            "--from",
            "0,0,0;1,0,0;2,0,0",
            "--to",
            "0,0,1;0,1,0;1,0,0",
        ],
        vec![
            "formfactor",
            "--from",
            "0,0,0;1,0,0;0,1,0",
            "--to",
            "0,0,1;0,1,0;1,0,0",
            "--method",
            "magic",
        ],
        vec![
            "formfactor",
            "--from",
            "0,0,0;1,0,0;0,1,0",
            "--to",
            "0,0,1;0,1,0;1,0,0",
            "--method",
            "hemicube",
            "--resolution",
            "7",
        ],
    ] {
        let out = illum(&args);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8(out.stderr).unwrap();
        assert_eq!(err.trim().lines().count(), 1, "{err}");
        assert!(err.starts_with("illum: --"), "{err}");
    }
}
