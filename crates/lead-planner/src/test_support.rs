//! What the strategies' unit tests share: asking a strategy for a lead that must exist.

use crate::{Lead, LeadQuery, LeadStrategy};
use rand::RngCore;
use transition_graph::TransitionGraph;

/// `strategy`'s lead for `query` on `graph`; panics (failing the test) when there is none.
pub(crate) fn lead_of<S: LeadStrategy + ?Sized>(
    strategy: &S,
    graph: &TransitionGraph,
    query: LeadQuery<'_>,
    rng: &mut dyn RngCore,
) -> Lead {
    strategy
        .lead(graph, query, rng)
        .expect("the query has a lead")
}
