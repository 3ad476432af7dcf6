//! The branches model exchange holds the hard stops on between events, as the FMU state
//! keeps them (`stops.held[i]`): one code per joint, all [`NOT_HELD`] while the stops are
//! not held (co-simulation, and model exchange before its first event).

use am100ib::robot::hard_stops::{Contact, Contacts, Side};
use am100ib::robot::N_JOINTS;

/// The code of `stops.held[i]` while the stops are not held.
pub const NOT_HELD: i32 = -1;

/// The code of a branch.
pub fn contact_code(c: Contact) -> i32 {
    match c {
        Contact::Free => 0,
        Contact::Ramp(Side::Upper) => 1,
        Contact::Full(Side::Upper) => 2,
        Contact::Ramp(Side::Lower) => 3,
        Contact::Full(Side::Lower) => 4,
    }
}

fn contact_of_code(code: i32) -> Option<Contact> {
    [
        Contact::Free,
        Contact::Ramp(Side::Upper),
        Contact::Full(Side::Upper),
        Contact::Ramp(Side::Lower),
        Contact::Full(Side::Lower),
    ]
    .into_iter()
    .find(|&c| contact_code(c) == code)
}

/// The branches `held` codes; `None` while they are not held (codes checked by [`check`];
/// the six are held or released together).
pub fn held_contacts(held: &[i32; N_JOINTS]) -> Option<Contacts> {
    if held.contains(&NOT_HELD) {
        return None;
    }
    Some(std::array::from_fn(|i| contact_of_code(held[i]).unwrap_or(Contact::Free)))
}

/// The codes of `contacts`.
pub fn codes_of(contacts: &Contacts) -> [i32; N_JOINTS] {
    std::array::from_fn(|i| contact_code(contacts[i]))
}

/// `Err` when a restored FMU state holds a branch code that is none, or holds some stops
/// and not others.
pub fn check(held: &[i32; N_JOINTS]) -> Result<(), String> {
    if let Some(i) = held.iter().position(|&c| c != NOT_HELD && contact_of_code(c).is_none()) {
        return Err(format!(
            "stops.held[{}] = {} is not a branch code (0..4, or {NOT_HELD}: not held)",
            i + 1,
            held[i]
        ));
    }
    if held.contains(&NOT_HELD) && held.iter().any(|&c| c != NOT_HELD) {
        return Err(format!("stops.held = {held:?}: the six stops are held or released together"));
    }
    Ok(())
}
