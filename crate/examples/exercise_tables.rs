//! Prints the exercise tables as JSON: the type names, answer kinds, mistake codes and
//! remark codes, and the parse errors' reasons, each in the order of its `ALL`.
//! `web/scripts/run.mjs` turns this into the TypeScript unions
//! (web/src/generated/exercise-codes.*), so that the two languages cannot name different
//! codes. Run: `cargo run -q -p quatlab --example exercise_tables`.

use quatlab::error::Reason;
use quatlab::exercise::{AnswerKind, Kind, Mistake, RemarkCode};

fn main() {
    let tables = serde_json::json!({
        "types": Kind::ALL.map(Kind::name).to_vec(),
        "answerKinds": AnswerKind::ALL.map(AnswerKind::name).to_vec(),
        "mistakes": Mistake::ALL.map(Mistake::code).to_vec(), // a Vec: serde serializes arrays of at most 32
        "remarks": RemarkCode::ALL.map(RemarkCode::code).to_vec(),
    });
    // The parse errors' reasons, added after the exercise tables (the same JSON object).
    let mut tables = tables;
    tables["parseReasons"] = serde_json::json!(Reason::ALL.map(Reason::name));
    println!("{tables}");
}
