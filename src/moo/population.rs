//! A population stored flat: genomes row by row (`n_var` genes each), objectives row by
//! row (`n_obj` values each), and the rank and crowding distance NSGA-II assigned.
//!
//! Flat storage means one allocation per buffer, reused from generation to generation,
//! instead of one per individual.

use serde::{Deserialize, Serialize};

use crate::moo::problem::Gene;

/// An evaluated, ranked population.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(bound = "G: Gene")]
#[serde(deny_unknown_fields)]
pub struct Population<G> {
    pub(crate) n_var: usize,
    pub(crate) n_obj: usize,
    #[serde(with = "packed")]
    pub(crate) genomes: Vec<G>,
    pub(crate) objectives: Vec<f64>,
    pub(crate) rank: Vec<u32>,
    /// `+inf` is stored as `null` (JSON has no infinity).
    #[serde(with = "inf_as_null")]
    pub(crate) crowding: Vec<f64>,
}

/// One member of a population, borrowed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Individual<'a, G> {
    /// The decision variables.
    pub genome: &'a [G],
    /// The objective values (minimised).
    pub objectives: &'a [f64],
    /// The index of its non-dominated front (0 is the best).
    pub rank: u32,
    /// Its crowding distance within its front at selection time.
    pub crowding: f64,
}

impl<G: Gene> Population<G> {
    pub(crate) fn empty(n_var: usize, n_obj: usize) -> Self {
        Population {
            n_var,
            n_obj,
            genomes: Vec::new(),
            objectives: Vec::new(),
            rank: Vec::new(),
            crowding: Vec::new(),
        }
    }

    /// The number of individuals.
    pub fn len(&self) -> usize {
        self.rank.len()
    }

    /// Whether there are no individuals (before the first generation).
    pub fn is_empty(&self) -> bool {
        self.rank.is_empty()
    }

    /// The number of decision variables.
    pub fn n_var(&self) -> usize {
        self.n_var
    }

    /// The number of objectives.
    pub fn n_obj(&self) -> usize {
        self.n_obj
    }

    /// Genome `i`.
    pub fn genome(&self, i: usize) -> &[G] {
        &self.genomes[i * self.n_var..(i + 1) * self.n_var]
    }

    /// The objective values of individual `i`.
    pub fn objectives(&self, i: usize) -> &[f64] {
        &self.objectives[i * self.n_obj..(i + 1) * self.n_obj]
    }

    /// Individual `i`.
    pub fn get(&self, i: usize) -> Individual<'_, G> {
        Individual {
            genome: self.genome(i),
            objectives: self.objectives(i),
            rank: self.rank[i],
            crowding: self.crowding[i],
        }
    }

    /// Every individual, in storage order.
    pub fn iter(&self) -> impl Iterator<Item = Individual<'_, G>> + '_ {
        (0..self.len()).map(move |i| self.get(i))
    }

    /// All genomes, row-major (`n_var` per individual).
    pub fn genomes_flat(&self) -> &[G] {
        &self.genomes
    }

    /// All objective values, row-major (`n_obj` per individual).
    pub fn objectives_flat(&self) -> &[f64] {
        &self.objectives
    }

    /// The rank of every individual.
    pub fn ranks(&self) -> &[u32] {
        &self.rank
    }

    /// The crowding distance of every individual.
    pub fn crowding(&self) -> &[f64] {
        &self.crowding
    }

    /// The non-dominated members (rank 0), in storage order.
    pub fn pareto_front(&self) -> impl Iterator<Item = Individual<'_, G>> + '_ {
        self.iter().filter(|m| m.rank == 0)
    }

    /// The distinct objective vectors of the non-dominated members, sorted
    /// lexicographically.
    pub fn front_objectives(&self) -> Vec<Vec<f64>> {
        let mut f: Vec<Vec<f64>> = self.pareto_front().map(|m| m.objectives.to_vec()).collect();
        f.sort_by(|a, b| {
            a.iter()
                .zip(b)
                .map(|(x, y)| x.total_cmp(y))
                .find(|o| o.is_ne())
                .unwrap_or(std::cmp::Ordering::Equal)
        });
        f.dedup();
        f
    }

    /// Checks that the buffers agree with each other.
    pub(crate) fn check(&self) -> Result<(), String> {
        let n = self.rank.len();
        if self.genomes.len() != n * self.n_var
            || self.objectives.len() != n * self.n_obj
            || self.crowding.len() != n
        {
            return Err(format!(
                "Population: buffers must hold {n} individuals of {} genes and {} objectives, got {} genes, {} objectives, {} crowding values",
                self.n_var,
                self.n_obj,
                self.genomes.len(),
                self.objectives.len(),
                self.crowding.len()
            ));
        }
        Ok(())
    }
}

/// Serialises gene buffers in their compact form ([`crate::moo::problem::PackedGenes`]).
pub(crate) mod packed {
    use serde::{Deserialize, Deserializer, Serialize, Serializer};

    use crate::moo::problem::{Gene, PackedGenes};

    pub fn serialize<G: Gene, S: Serializer>(xs: &[G], s: S) -> Result<S::Ok, S::Error> {
        G::pack(xs).serialize(s)
    }

    pub fn deserialize<'de, G: Gene, D: Deserializer<'de>>(d: D) -> Result<Vec<G>, D::Error> {
        G::unpack(PackedGenes::deserialize(d)?).map_err(serde::de::Error::custom)
    }

    /// The same for an optional buffer.
    pub mod option {
        use super::*;

        pub fn serialize<G: Gene, S: Serializer>(
            xs: &Option<Vec<G>>,
            s: S,
        ) -> Result<S::Ok, S::Error> {
            xs.as_deref().map(G::pack).serialize(s)
        }

        pub fn deserialize<'de, G: Gene, D: Deserializer<'de>>(
            d: D,
        ) -> Result<Option<Vec<G>>, D::Error> {
            Option::<PackedGenes>::deserialize(d)?
                .map(G::unpack)
                .transpose()
                .map_err(serde::de::Error::custom)
        }
    }
}

/// Serialises `f64`s with `+inf` as `null`, for formats (JSON) without infinities.
mod inf_as_null {
    use serde::{Deserialize, Deserializer, Serialize, Serializer};

    pub fn serialize<S: Serializer>(xs: &[f64], s: S) -> Result<S::Ok, S::Error> {
        let v: Vec<Option<f64>> = xs
            .iter()
            .map(|&x| if x == f64::INFINITY { None } else { Some(x) })
            .collect();
        v.serialize(s)
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<f64>, D::Error> {
        let v: Vec<Option<f64>> = Vec::deserialize(d)?;
        Ok(v.into_iter().map(|x| x.unwrap_or(f64::INFINITY)).collect())
    }
}
