//! The paper's own experiments (`capture`, `evolve`, `select`, `narrated`) and the numbers
//! the paper reports, to print beside ours.

pub mod capture;
pub mod evolve;
pub mod narrated;
pub mod select;

use crate::game::Speeds;

/// Table 2: normalised hypervolume of the final front, `[goal][input]`, for the two
/// scenarios the paper reports (it has none for the superior defender).
pub fn table2(speeds: Speeds) -> Option<[[f64; 3]; 3]> {
    match speeds {
        Speeds::Equal => Some([
            [0.88, 0.856, 0.894],
            [0.935, 0.858, 0.911],
            [0.857, 0.833, 0.766],
        ]),
        Speeds::SuperiorInvader => Some([
            [0.922, 0.891, 0.909],
            [0.937, 0.904, 0.929],
            [0.87, 0.887, 0.842],
        ]),
        Speeds::SuperiorDefender => None,
    }
}

/// Table 3: the selected members' `(f1, f2)` = `(m, 1/d)`, `[goal][input]`.
pub fn table3(speeds: Speeds) -> Option<[[(f64, f64); 3]; 3]> {
    match speeds {
        Speeds::Equal => Some([
            [(4.0, 0.091), (4.0, 0.217), (4.0, 0.108)],
            [(3.0, 0.062), (4.0, 0.163), (3.0, 0.124)],
            [(3.0, 0.127), (3.0, 0.144), (5.0, 0.173)],
        ]),
        Speeds::SuperiorInvader => Some([
            [(3.0, 0.073), (6.0, 0.086), (3.0, 0.077)],
            [(4.0, 0.043), (4.0, 0.072), (4.0, 0.754)],
            [(1.0, 0.363), (3.0, 0.112), (1.0, 0.363)],
        ]),
        Speeds::SuperiorDefender => None,
    }
}
