//! The answer reader as an expression reader: the reproducers of issue 18 (factored forms
//! read to their true values, products of quaternions refused, lists with `;`), and a
//! property test: random expression trees over the reals and i, j, k, printed in the
//! notations students use, read back to the tree's own value.

use glam::DQuat;
use proptest::prelude::*;
use quatlab::parse::{matrix, number, quaternion, vector, ComponentOrder, Reason};
use quatlab::ErrorCode;
use std::f64::consts::PI;

type Q = [f64; 4];

fn wxyz(q: DQuat) -> Q {
    [q.w, q.x, q.y, q.z]
}

fn read(text: &str) -> Q {
    quaternion(text, ComponentOrder::Wxyz).map(wxyz).unwrap_or_else(|e| panic!("{text:?}: {}", e.message()))
}

fn close(a: Q, b: Q, tolerance: f64) -> bool {
    a.iter().zip(b).all(|(x, y)| (x - y).abs() <= tolerance)
}

#[test]
fn factored_forms_read_to_their_true_values() {
    let (r3, r2) = (3f64.sqrt(), 2f64.sqrt());
    for (text, expected) in [
        // The reproducers.
        ("1 + 2(i + j)", [1.0, 2.0, 2.0, 0.0]),
        ("1 - 2(i + j)", [1.0, -2.0, -2.0, 0.0]),
        ("√3/2 + (√2/4)(-i - k)", [r3 / 2.0, -r2 / 4.0, 0.0, -r2 / 4.0]),
        ("cos(30°) + sin(30°)(-i - k)/√2", [r3 / 2.0, -0.5 / r2, 0.0, -0.5 / r2]),
        ("√3/2 + (-√2/4 i - √2/4 k)", [r3 / 2.0, -r2 / 4.0, 0.0, -r2 / 4.0]),
        ("1 + (i)", [1.0, 1.0, 0.0, 0.0]),
        ("(1 + i)/2 + (j + k)/2", [0.5; 4]),
        ("i + 2(j − k) + 3", [3.0, 1.0, 2.0, -2.0]),
        // Scalar multiples before and after, written or implicit.
        ("2(i + j)", [0.0, 2.0, 2.0, 0.0]),
        ("(i + j)2", [0.0, 2.0, 2.0, 0.0]),
        ("(i + j)·2", [0.0, 2.0, 2.0, 0.0]),
        ("(i + j) × 2", [0.0, 2.0, 2.0, 0.0]),
        ("2 * (i + j)", [0.0, 2.0, 2.0, 0.0]),
        ("i(2)", [0.0, 2.0, 0.0, 0.0]),
        ("i√2", [0.0, r2, 0.0, 0.0]),
        ("sin(30°)(-i - k)/√2", [0.0, -0.5 / r2, 0.0, -0.5 / r2]),
        ("(√2/4)(-i - k)", [0.0, -r2 / 4.0, 0.0, -r2 / 4.0]),
        ("-(1 + i)", [-1.0, -1.0, 0.0, 0.0]),
        ("((1 + (i + (j + (k)))))", [1.0; 4]),
        ("2(3(i + 1))", [6.0, 6.0, 0.0, 0.0]),
        ("(1 + i)/(1 + 1)", [0.5, 0.5, 0.0, 0.0]),
        ("(1 + i)/2/2", [0.25, 0.25, 0.0, 0.0]),
        ("cos 45° + sin 45° (i + j)/√2", [0.5f64.sqrt(), 0.5, 0.5, 0.0]),
        ("cos 1.5 + sin 1.5 k", [1.5f64.cos(), 0.0, 0.0, 1.5f64.sin()]),
        // Sums combine with quaternion arithmetic.
        ("i + i", [0.0, 2.0, 0.0, 0.0]),
        ("1 + 2i + 3", [4.0, 2.0, 0.0, 0.0]),
        ("i - i", [0.0; 4]),
        // A non-real factor after a divisor multiplies the quotient (dividing by a
        // quaternion is refused, so that is the one reading): as students write halves.
        ("1/2(1 + i)", [0.5, 0.5, 0.0, 0.0]),
        ("1/2 (1 + i + j + k)", [0.5; 4]),
        ("√2/2k", [0.0, 0.0, 0.0, r2 / 2.0]),
        ("√2/4 i", [0.0, r2 / 4.0, 0.0, 0.0]),
        // Decimal commas where no comma separates numbers.
        ("0,5(i + j)", [0.0, 0.5, 0.5, 0.0]),
        ("(1 + i)/2,5", [0.4, 0.4, 0.0, 0.0]),
        // Square brackets around the whole, as before.
        ("[1 + i]", [1.0, 1.0, 0.0, 0.0]),
        ("[0,5 + 0,5k]", [0.5, 0.0, 0.0, 0.5]),
    ] {
        let got = read(text);
        assert!(close(got, expected, 1e-15), "{text:?} read as {got:?}, not {expected:?}");
    }
}

/// The error of reading `text` as a quaternion: (position, reason).
fn refusal(text: &str) -> (Option<usize>, Option<Reason>) {
    match quaternion(text, ComponentOrder::Wxyz) {
        Ok(q) => panic!("{text:?} read as {q:?}"),
        Err(e) => {
            assert_eq!(e.code, ErrorCode::Parse, "{text:?}");
            assert!(e.position.is_some_and(|p| e.message().contains(&format!("column {}", p + 1))), "{text:?}: {}", e.message());
            (e.position, e.reason())
        }
    }
}

#[test]
fn products_of_quaternions_and_quaternion_divisors_are_refused() {
    use Reason::{QuaternionProduct, RealOnly};
    for (text, position, reason) in [
        // At the second factor: the question of a multiply exercise is not its answer.
        ("(1 + i)(1 + j)", 7, QuaternionProduct),
        ("(1+i)*(1+j)", 6, QuaternionProduct),
        ("(1 + i) · (1 + j)", 10, QuaternionProduct),
        ("i·j", 2, QuaternionProduct),
        ("i j", 2, QuaternionProduct),
        ("2i(3j)", 2, QuaternionProduct),
        ("(-2 - j + 2k)(-2 + k)", 13, QuaternionProduct),
        // Non-real by its form, whatever its value.
        ("(i - i)(1 + j)", 7, QuaternionProduct),
        ("1/2(1 + i)(1 + j)", 10, QuaternionProduct),
        // Only a real number divides, and √, sin, cos, tan take only a real one.
        ("1/(1 + i)", 2, RealOnly),
        ("(1 + j)/(i)", 8, RealOnly),
        ("1/i", 2, RealOnly),
        ("√i", 1, RealOnly),
        ("sqrt(2 + i)", 5, RealOnly),
        ("sin(1 + i)", 4, RealOnly),
        ("cos i", 4, RealOnly),
    ] {
        assert_eq!(refusal(text), (Some(position), Some(reason)), "{text:?}");
    }
    // A typo of two units in a row stays the typo it was (the student meant one unit).
    assert_eq!(refusal("0.7071 - 0.7071jj"), (Some(16), Some(Reason::UnknownWord)));
}

#[test]
fn errors_are_at_a_character_that_cannot_stand_there() {
    for text in ["1 + (i)", "√3/2 + (-√2/4 i - √2/4 k)", "(1 + i)/2 + (j + k)/2", "i + 2(j − k) + 3"] {
        assert!(quaternion(text, ComponentOrder::Wxyz).is_ok(), "{text:?}");
    }
    // No error is at a space: spaces stand between any tokens, so what follows is wrong.
    for text in ["1 + ) ", "(1 + i) 2", "1 + (1, 2, 3)", "0.5 + 0.5i q", "2 3i", "1 + * i"] {
        let e = quaternion(text, ComponentOrder::Wxyz).expect_err(text);
        let at = e.position.and_then(|p| text.chars().nth(p));
        assert!(at.is_some_and(|c| !c.is_whitespace()), "{text:?}: error at {at:?}: {}", e.message());
    }
    // "expected a number" only where a number could stand.
    for (text, position, expected) in [
        ("1 +", 3, "expected a number or i, j, k"),
        ("(1 + i)/", 8, "expected a number or i, j, k"),
        ("0.5q", 3, "expected i, j, k, an operator or the end"),
        ("0.5iq", 4, "expected an operator or the end"),
        ("(1 + i) 2", 8, "expected i, j, k, an operator or the end"),
    ] {
        let e = quaternion(text, ComponentOrder::Wxyz).expect_err(text);
        assert_eq!(e.position, Some(position), "{text:?}: {}", e.message());
        assert!(e.message().contains(expected), "{text:?}: {}", e.message());
    }
}

#[test]
fn semicolons_separate_numbers_written_with_decimal_commas() {
    let v = |text: &str| vector(text).map(|v| v.to_array()).unwrap_or_else(|e| panic!("{text:?}: {}", e.message()));
    assert_eq!(v("(0,5774; -0,5774; 0,5774)"), [0.5774, -0.5774, 0.5774]);
    assert_eq!(v("0,5; 0; 1"), [0.5, 0.0, 1.0]);
    assert_eq!(v("[1,5 ; 2 ; 3,25]"), [1.5, 2.0, 3.25]);
    assert_eq!(v("(√2/2; 0; -√2/2)"), [0.5f64.sqrt(), 0.0, -(0.5f64.sqrt())]);
    let r3 = 1.0 / 3f64.sqrt();
    assert_eq!(v("(1; -1; 1)/√3"), [r3, -r3, r3]);
    // Commas that can only be decimal commas, in a list separated by spaces.
    assert_eq!(v("0,5 0 -0,25"), [0.5, 0.0, -0.25]);
    assert_eq!(v("(1 + 1,0,0)"), [2.0, 0.0, 0.0], "commas that separate numbers still do");
    assert_eq!(v("0,0,1"), [0.0, 0.0, 1.0]);
    assert_eq!(read("0,5; 0,5; 0,5; 0,5"), [0.5; 4]);
    assert_eq!(read("(0,5; -0,5; 0; 0)"), [0.5, -0.5, 0.0, 0.0]);
    assert_eq!(read("0,7071 - 0,7071j"), [0.7071, 0.0, -0.7071, 0.0]);
    // Matrices keep `;` between rows, with decimal commas in rows separated by spaces.
    let id = vec![1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0];
    assert_eq!(matrix("1 0 0; 0 1 0; 0 0 1", 3), Ok(id));
    assert_eq!(matrix("0,5 0 0; 0 1 0; 0 0 1", 3), Ok(vec![0.5, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]));
    assert_eq!(matrix("1, 0, 0; 0, 1, 0; 0, 0, 1", 3).map(|m| m.len()), Ok(9));
    // Still refused: a decimal comma among commas that separate, an empty item.
    for (text, position, reason) in [("(0,5, 1, 0)", 2, Reason::DecimalComma), ("(0,5;; 1)", 5, Reason::MissingNumber), ("(1; 2)", 5, Reason::WrongCount)] {
        let e = vector(text).expect_err(text);
        assert_eq!((e.position, e.reason()), (Some(position), Some(reason)), "{text:?}: {}", e.message());
    }
}

#[test]
fn quaternion_expressions_nest_to_the_limit_and_no_further() {
    let nested = |d: usize, inner: &str| format!("{}{inner}{}", "2(".repeat(d), ")".repeat(d));
    let got = read(&nested(quatlab::parse::MAX_DEPTH, "i"));
    assert_eq!(got, [0.0, 2f64.powi(64), 0.0, 0.0]);
    let e = quaternion(&nested(quatlab::parse::MAX_DEPTH + 1, "i"), ComponentOrder::Wxyz).expect_err("too deep");
    assert_eq!(e.reason(), Some(Reason::TooDeep), "{}", e.message());
    for text in ["(".repeat(100_000), "2(".repeat(50_000) + "i", format!("{}i", "-".repeat(100_000)), "i".repeat(100_000)] {
        let r = quaternion(&text, ComponentOrder::Wxyz);
        assert!(r.is_ok() || r.is_err_and(|e| e.code == ErrorCode::Parse && e.reason().is_some()));
    }
}

// ---------------------------------------------------------------------------------------
// The property: random expression trees, printed as students write them, read back.

/// An expression over the reals and i, j, k. Real trees (no `Unit`) stand where a real
/// number must: factors beside a quaternion, divisors, what √ and the functions take.
#[derive(Clone, Debug)]
enum Tree {
    /// mantissa · 10^-decimals
    Number(u32, u8),
    Root(u32),
    Pi,
    /// sin, cos or tan (0, 1, 2) of an angle: tenths of a degree, or (with `radians`) that
    /// number of thousandths of a radian.
    Trig(u8, i32, bool),
    Unit(u8),
    Sum(Box<Tree>, Box<Tree>, bool),
    /// A real factor and a factor: before or after, written or implicit.
    Scale(Box<Tree>, Box<Tree>),
    /// A quotient by a real tree.
    Quotient(Box<Tree>, Box<Tree>),
    Negative(Box<Tree>),
    Parenthesized(Box<Tree>),
}

/// The value of a tree, and a bound on the size of what its evaluation adds and
/// multiplies: two evaluations in f64 differ by a few ulps of the bound, not of the value
/// (`(1 + 10⁻⁹) − 1` is small, its rounding errors are not).
fn evaluate(t: &Tree) -> (Q, f64) {
    let norm = |q: Q| q.iter().map(|c| c * c).sum::<f64>().sqrt();
    match t {
        Tree::Number(m, d) => {
            let v = f64::from(*m) / 10f64.powi(i32::from(*d));
            ([v, 0.0, 0.0, 0.0], v)
        }
        Tree::Root(n) => ([f64::from(*n).sqrt(), 0.0, 0.0, 0.0], f64::from(*n).sqrt()),
        Tree::Pi => ([PI, 0.0, 0.0, 0.0], PI),
        Tree::Trig(f, a, radians) => {
            let x = if *radians { f64::from(*a) / 1000.0 } else { f64::from(*a) / 10.0 * PI / 180.0 };
            let v = [x.sin(), x.cos(), x.tan()][usize::from(*f % 3)];
            ([v, 0.0, 0.0, 0.0], v.abs().max(1.0) * x.abs().max(1.0))
        }
        Tree::Unit(u) => {
            let mut q = [0.0; 4];
            q[usize::from(*u % 3) + 1] = 1.0;
            (q, 1.0)
        }
        Tree::Sum(a, b, minus) => {
            let ((a, ma), (b, mb)) = (evaluate(a), evaluate(b));
            let s = if *minus { -1.0 } else { 1.0 };
            ([a[0] + s * b[0], a[1] + s * b[1], a[2] + s * b[2], a[3] + s * b[3]], ma + mb)
        }
        Tree::Scale(r, q) => {
            let ((r, mr), (q, mq)) = (evaluate(r), evaluate(q));
            (q.map(|c| r[0] * c), mr * mq)
        }
        Tree::Quotient(q, d) => {
            let ((q, mq), (d, md)) = (evaluate(q), evaluate(d));
            (q.map(|c| c / d[0]), mq / d[0].abs() + norm(q) * md / (d[0] * d[0]))
        }
        Tree::Negative(a) => {
            let (a, m) = evaluate(a);
            (a.map(|c| -c), m)
        }
        Tree::Parenthesized(a) => evaluate(a),
    }
}

fn has_unit(t: &Tree) -> bool {
    match t {
        Tree::Unit(_) => true,
        Tree::Sum(a, b, _) | Tree::Scale(a, b) | Tree::Quotient(a, b) => has_unit(a) || has_unit(b),
        Tree::Negative(a) | Tree::Parenthesized(a) => has_unit(a),
        _ => false,
    }
}

fn leaf() -> impl Strategy<Value = Tree> {
    prop_oneof![
        (0u32..100_000, 0u8..5).prop_map(|(m, d)| Tree::Number(m, d)),
        (1u32..50).prop_map(Tree::Root),
        Just(Tree::Pi),
        // tan away from its poles: within 80° of 0° or 180°.
        (0u8..3, -3600i32..3600, any::<bool>())
            .prop_map(|(f, a, r)| Tree::Trig(f, a, r))
            .prop_filter("tan near a pole", |t| !matches!(t, Tree::Trig(2, ..)) || evaluate(t).0[0].abs() < 6.0),
    ]
}

fn real_tree() -> impl Strategy<Value = Tree> {
    leaf().prop_recursive(3, 12, 2, |inner| {
        prop_oneof![
            (inner.clone(), inner.clone(), any::<bool>()).prop_map(|(a, b, m)| Tree::Sum(Box::new(a), Box::new(b), m)),
            (inner.clone(), inner.clone()).prop_map(|(a, b)| Tree::Scale(Box::new(a), Box::new(b))),
            (inner.clone(), inner.clone()).prop_map(|(a, b)| Tree::Quotient(Box::new(a), Box::new(b))),
            inner.clone().prop_map(|a| Tree::Negative(Box::new(a))),
            inner.prop_map(|a| Tree::Parenthesized(Box::new(a))),
        ]
    })
}

fn quaternion_tree() -> impl Strategy<Value = Tree> {
    let leaves = prop_oneof![3 => (0u8..3).prop_map(Tree::Unit), 1 => leaf()];
    leaves.prop_recursive(4, 24, 2, |inner| {
        prop_oneof![
            3 => (inner.clone(), inner.clone(), any::<bool>()).prop_map(|(a, b, m)| Tree::Sum(Box::new(a), Box::new(b), m)),
            2 => (real_tree(), inner.clone()).prop_map(|(r, q)| Tree::Scale(Box::new(r), Box::new(q))),
            1 => (inner.clone(), real_tree()).prop_map(|(q, d)| Tree::Quotient(Box::new(q), Box::new(d))),
            1 => inner.clone().prop_map(|a| Tree::Negative(Box::new(a))),
            1 => inner.prop_map(|a| Tree::Parenthesized(Box::new(a))),
        ]
    })
}

/// How a student writes: each choice is one of the notations of the reader.
#[derive(Clone, Copy, Debug)]
struct Style {
    /// Spaces around operators and between factors.
    spaces: bool,
    /// Scalar products written implicitly (`2(i + j)`), else with `times`.
    implicit: bool,
    times: &'static str,
    sqrt_word: bool,
    minus: &'static str,
    decimal_comma: bool,
    /// A real factor after the quaternion (`(i + j)2`, `(i + j)·2`), else before.
    after: bool,
    /// Degrees written `°` or ` deg`.
    deg_word: bool,
    pi_word: bool,
    /// `sin 30°` without parentheses where it can stand so.
    bare_trig: bool,
}

fn style() -> impl Strategy<Value = Style> {
    (any::<[bool; 9]>(), prop::sample::select(vec!["*", "×", "·"]), prop::sample::select(vec!["-", "−"])).prop_map(|(b, times, minus)| Style {
        spaces: b[0],
        implicit: b[1],
        times,
        sqrt_word: b[2],
        minus,
        decimal_comma: b[3],
        after: b[4],
        deg_word: b[5],
        pi_word: b[6],
        bare_trig: b[7] && b[8],
    })
}

/// How tightly a printed text binds, loosest first: what may stand as an operand where.
#[derive(Clone, Copy, PartialEq, PartialOrd)]
enum Binding {
    Sum,
    Product,
    Signed,
    Juxtaposition,
    /// A number, a root, π, a unit, a function in parentheses, a parenthesis.
    Atom,
}

struct Printer {
    style: Style,
    /// Decimal commas may be printed (the text is read where a comma separates nothing).
    commas: bool,
}

impl Printer {
    fn op(&self, o: &str) -> String {
        if self.style.spaces { format!(" {o} ") } else { o.to_owned() }
    }

    fn gap(&self) -> &'static str {
        if self.style.spaces { " " } else { "" }
    }

    /// `t` printed to bind at least as tightly as `need` (in parentheses if it does not).
    fn at_least(&self, t: &Tree, need: Binding, bare_ok: bool) -> String {
        let (text, binding) = self.print(t, bare_ok);
        if binding >= need { text } else { format!("({text})") }
    }

    fn print(&self, t: &Tree, bare_ok: bool) -> (String, Binding) {
        let s = self.style;
        match t {
            Tree::Number(m, d) => {
                let text = if *d == 0 { m.to_string() } else { format!("{}.{:0w$}", m / 10u32.pow(u32::from(*d)), m % 10u32.pow(u32::from(*d)), w = usize::from(*d)) };
                (if self.commas && s.decimal_comma { text.replace('.', ",") } else { text }, Binding::Atom)
            }
            Tree::Root(n) => (if s.sqrt_word { format!("sqrt({n})") } else { format!("√{n}") }, Binding::Atom),
            Tree::Pi => ((if s.pi_word { "pi" } else { "π" }).to_owned(), Binding::Atom),
            Tree::Trig(f, a, radians) => {
                let name = ["sin", "cos", "tan"][usize::from(*f % 3)];
                let (value, unit) = if *radians { (f64::from(*a) / 1000.0, " rad") } else { (f64::from(*a) / 10.0, if s.deg_word { " deg" } else { "°" }) };
                let mut value = format!("{value}");
                if self.commas && s.decimal_comma {
                    value = value.replace('.', ",");
                }
                let value = value.replace('-', s.minus);
                if bare_ok && s.bare_trig && !radians {
                    (format!("{name} {value}{unit}"), Binding::Sum)
                } else {
                    (format!("{name}({value}{unit})"), Binding::Atom)
                }
            }
            Tree::Unit(u) => (["i", "j", "k"][usize::from(*u % 3)].to_owned(), Binding::Atom),
            Tree::Sum(a, b, minus) => {
                let left = self.at_least(a, Binding::Sum, bare_ok);
                let right = self.at_least(b, Binding::Product, bare_ok);
                (format!("{left}{}{right}", self.op(if *minus { s.minus } else { "+" })), Binding::Sum)
            }
            Tree::Scale(r, q) if s.implicit && s.after && matches!(**r, Tree::Number(..)) => {
                // `(i + j)2`: a number right after a parenthesis.
                (format!("({}){}", self.print(q, false).0, self.print(r, false).0), Binding::Juxtaposition)
            }
            Tree::Scale(r, q) if s.implicit => {
                let left = self.at_least(r, Binding::Juxtaposition, false);
                let right = match **q {
                    Tree::Unit(_) | Tree::Root(_) | Tree::Pi | Tree::Trig(..) | Tree::Parenthesized(_) => self.print(q, false).0,
                    _ => format!("({})", self.print(q, false).0),
                };
                (format!("{left}{}{right}", self.gap()), Binding::Juxtaposition)
            }
            Tree::Scale(r, q) => {
                let (a, b) = if s.after { (q, r) } else { (r, q) };
                let left = self.at_least(a, Binding::Product, false);
                let right = self.at_least(b, Binding::Signed, false);
                (format!("{left}{}{right}", self.op(s.times)), Binding::Product)
            }
            Tree::Quotient(q, d) => {
                let left = self.at_least(q, Binding::Product, false);
                let right = self.at_least(d, Binding::Juxtaposition, false);
                (format!("{left}{}{right}", self.op("/")), Binding::Product)
            }
            Tree::Negative(a) => (format!("{}{}", s.minus, self.at_least(a, Binding::Juxtaposition, false)), Binding::Signed),
            Tree::Parenthesized(a) => (format!("({})", self.print(a, false).0), Binding::Atom),
        }
    }
}

/// Whether a tree is fit to read: divisors far from 0 (relative to their own size).
fn fit(t: &Tree) -> bool {
    match t {
        Tree::Quotient(q, d) => {
            let (v, m) = evaluate(d);
            v[0].abs() > 1e-3 * m.max(1.0) && fit(q) && fit(d)
        }
        Tree::Sum(a, b, _) | Tree::Scale(a, b) => fit(a) && fit(b),
        Tree::Negative(a) | Tree::Parenthesized(a) => fit(a),
        _ => true,
    }
}

fn cases() -> u32 {
    std::env::var("QUATLAB_EXPRESSION_CASES").ok().and_then(|n| n.parse().ok()).unwrap_or(1000)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(cases()))]

    #[test]
    fn expression_trees_read_back_to_their_value(tree in quaternion_tree().prop_filter("divisors away from 0", fit), style in style()) {
        let (expected, size) = evaluate(&tree);
        // Decimal commas only where a comma separates nothing: with i, j or k in the text.
        let printer = Printer { style, commas: has_unit(&tree) };
        let text = printer.print(&tree, true).0;
        let got = if has_unit(&tree) { quaternion(&text, ComponentOrder::Wxyz).map(wxyz) } else { number(&text).map(|w| [w, 0.0, 0.0, 0.0]) };
        prop_assert!(got.is_ok(), "{} ({:?}): {}", text, tree, got.err().map(|e| e.message()).unwrap_or_default());
        let got = got.unwrap_or_default();
        prop_assert!(close(got, expected, 1e-12 * size.max(1e-300)), "{}: read {:?}, the tree is {:?} (size {})", text, got, expected, size);
    }

    #[test]
    fn real_trees_read_back_as_numbers(tree in real_tree().prop_filter("divisors away from 0", fit), style in style()) {
        let (expected, size) = evaluate(&tree);
        let text = Printer { style, commas: true }.print(&tree, true).0;
        let got = number(&text);
        prop_assert!(got.is_ok(), "{} ({:?}): {}", text, tree, got.err().map(|e| e.message()).unwrap_or_default());
        let got = got.unwrap_or_default();
        prop_assert!((got - expected[0]).abs() <= 1e-12 * size.max(1e-300), "{}: {} vs {}", text, got, expected[0]);
    }
}

