//! C `printf("%g")` number formatting, as the official simulator prints every decimal it sends
//! (spec §8.4): at most 6 significant digits, trailing zeros removed, exponent form when the
//! decimal exponent is below −4 or at least 6.

/// Formats `v` exactly as C's `%g` (precision 6) does, e.g. `2.5`, `100`, `843.2`, `1e+06`,
/// `1.5e-05`, `-0`, `inf`, `nan`.
pub fn g(v: f64) -> String {
    g_prec(v, 6)
}

/// Formats `v` as C's `%.{precision}g` (a precision of 0 counts as 1).
pub fn g_prec(v: f64, precision: usize) -> String {
    if v.is_nan() {
        return if v.is_sign_negative() {
            "-nan".into()
        } else {
            "nan".into()
        };
    }
    if v.is_infinite() {
        return if v < 0.0 { "-inf".into() } else { "inf".into() };
    }
    let p = precision.max(1);
    if v == 0.0 {
        return if v.is_sign_negative() {
            "-0".into()
        } else {
            "0".into()
        };
    }
    // The exponent after rounding to `p` significant digits decides the style.
    let sci = format!("{:.*e}", p - 1, v);
    let (mantissa, exp) = match sci.split_once('e') {
        Some((m, e)) => (m.to_string(), e.parse::<i32>().unwrap_or(0)),
        None => (sci.clone(), 0),
    };
    if exp < -4 || exp >= p as i32 {
        let m = strip_zeros(&mantissa);
        let sign = if exp < 0 { '-' } else { '+' };
        format!("{m}e{sign}{:02}", exp.unsigned_abs())
    } else {
        let decimals = (p as i32 - 1 - exp).max(0) as usize;
        strip_zeros(&format!("{:.*}", decimals, v))
    }
}

/// Removes trailing zeros after a decimal point, and the point itself if nothing follows it.
fn strip_zeros(s: &str) -> String {
    if !s.contains('.') {
        return s.to_string();
    }
    let t = s.trim_end_matches('0');
    t.strip_suffix('.').unwrap_or(t).to_string()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn matches_glibc_printf_g() {
        // Expected strings are what glibc's printf("%g") prints for these values.
        let cases: &[(f64, &str)] = &[
            (0.0, "0"),
            (-0.0, "-0"),
            (2.5, "2.5"),
            (100.0, "100"),
            (843.2, "843.2"),
            (-89.0, "-89"),
            (0.1, "0.1"),
            (1.0 / 3.0, "0.333333"),
            (2.0 / 3.0, "0.666667"),
            (123456.0, "123456"),
            (1234567.0, "1.23457e+06"),
            (999999.5, "1e+06"),
            (100000.0, "100000"),
            (1e6, "1e+06"),
            (0.0001, "0.0001"),
            (0.00001, "1e-05"),
            (0.000015, "1.5e-05"),
            (std::f64::consts::PI, "3.14159"),
            (-0.05, "-0.05"),
            (845.2, "845.2"),
            (7.0000001, "7"),
            (27.5, "27.5"),
            (1e100, "1e+100"),
            (f64::INFINITY, "inf"),
            (f64::NEG_INFINITY, "-inf"),
            (0.30000000000000004, "0.3"),
            (12.34565, "12.3456"), // 12.34565 is below the tie in binary
        ];
        for &(v, want) in cases {
            assert_eq!(g(v), want, "g({v:?})");
        }
    }

    #[test]
    fn precision_variants() {
        assert_eq!(g_prec(std::f64::consts::PI, 3), "3.14");
        assert_eq!(g_prec(1234.0, 2), "1.2e+03");
        assert_eq!(g_prec(0.5, 0), "0.5");
    }
}
