//! The two bits of awk behaviour the official scorers' output depends on: how a number prints
//! in a string concatenation (`CONVFMT = "%.6g"`, integral values as integers) and how a
//! string's numeric value is read (its longest numeric prefix, else 0).

/// A number as awk's `"text" x` prints it.
pub fn number(v: f64) -> String {
    if v.is_nan() {
        return "nan".into();
    }
    if v.is_infinite() {
        return if v > 0.0 { "inf" } else { "-inf" }.into();
    }
    if v == v.trunc() && v.abs() < 1e15 {
        return format!("{}", v as i64);
    }
    g6(v)
}

/// gawk's `x ^ n` for a whole n ≥ 0 (`calc_exp_posint`: squaring, in this order).
pub fn power(mut x: f64, mut n: u64) -> f64 {
    if n == 0 {
        return 1.0;
    }
    let mut mult = 1.0;
    while n > 1 {
        if n % 2 == 1 {
            mult *= x;
        }
        x *= x;
        n /= 2;
    }
    mult * x
}

/// C's `%.6g`.
fn g6(v: f64) -> String {
    let sci = format!("{v:.5e}");
    let (mantissa, exp) = sci.split_once('e').unwrap_or((sci.as_str(), "0"));
    let exp: i32 = exp.parse().unwrap_or(0);
    if !(-4..6).contains(&exp) {
        let m = trim_zeros(mantissa);
        let sign = if exp < 0 { '-' } else { '+' };
        return format!("{m}e{sign}{:02}", exp.abs());
    }
    let decimals = usize::try_from(5 - exp).unwrap_or(0);
    trim_zeros(&format!("{v:.decimals$}")).to_string()
}

fn trim_zeros(s: &str) -> &str {
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.')
    } else {
        s
    }
}

/// The numeric value awk gives a string: leading blanks skipped, then the longest prefix that
/// is a decimal number (sign, digits, point, exponent), else 0.
pub fn numeric_value(s: &str) -> f64 {
    let t = s.trim_start_matches([' ', '\t', '\n']);
    let b = t.as_bytes();
    let mut end = 0;
    let mut best = 0.0;
    let mut i = 0;
    if i < b.len() && (b[i] == b'+' || b[i] == b'-') {
        i += 1;
    }
    let digits_from = |mut k: usize| {
        while k < b.len() && b[k].is_ascii_digit() {
            k += 1;
        }
        k
    };
    let int_end = digits_from(i);
    let mut k = int_end;
    if k < b.len() && b[k] == b'.' {
        k = digits_from(k + 1);
    }
    if k > i && !(k == i + 1 && b[i] == b'.') {
        end = k;
        if k < b.len() && (b[k] == b'e' || b[k] == b'E') {
            let mut e = k + 1;
            if e < b.len() && (b[e] == b'+' || b[e] == b'-') {
                e += 1;
            }
            let e_end = digits_from(e);
            if e_end > e {
                end = e_end;
            }
        }
    }
    if end > 0 {
        best = t[..end].parse().unwrap_or(0.0);
    }
    best
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_print_as_awk_concatenation_does() {
        assert_eq!(number(1305.0), "1305");
        assert_eq!(number(-15.0), "-15");
        assert_eq!(number(0.85 * 1000.0), "850");
        assert_eq!(number(1109.25), "1109.25");
        assert_eq!(number(0.9210526315789473), "0.921053");
        assert_eq!(number(1234567.5), "1.23457e+06");
        assert_eq!(number(0.00001234), "1.234e-05");
        assert_eq!(number(0.5), "0.5");
    }

    #[test]
    fn numeric_value_reads_the_numeric_prefix() {
        assert_eq!(numeric_value("24.000000"), 24.0);
        assert_eq!(numeric_value("  -2e1x"), -20.0);
        assert_eq!(numeric_value("-|X"), 0.0);
        assert_eq!(numeric_value(""), 0.0);
        assert_eq!(numeric_value(".5"), 0.5);
        assert_eq!(numeric_value("3e"), 3.0);
    }
}
