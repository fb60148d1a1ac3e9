//! How the search stores product states: packed a few bits per region
//! into `W` words ([`Codec`]), in a table whose slots hold the words.

use super::*;

/// Packs a product state (canonical regions, automaton state) into `W`
/// words: a few bits per region, then the automaton state. Two words hold
/// the usual teams; wider teams take more ([`search`] picks the width).
#[derive(Clone, Copy, Debug)]
pub struct Codec<const W: usize> {
    n: usize,
    region_bits: u32,
    state_bits: u32,
}
pub(super) fn put<const W: usize>(key: &mut [u64; W], at: u32, width: u32, v: u64) {
    let (word, shift) = ((at / 64) as usize, at % 64);
    key[word] |= v << shift;
    if shift + width > 64 {
        key[word + 1] |= v >> (64 - shift);
    }
}
pub(super) fn get<const W: usize>(key: &[u64; W], at: u32, width: u32) -> u64 {
    let (word, shift) = ((at / 64) as usize, at % 64);
    let mut v = key[word] >> shift;
    if shift + width > 64 {
        v |= key[word + 1] << (64 - shift);
    }
    v & ((1u64 << width) - 1)
}
impl<const W: usize> Codec<W> {
    /// A codec for `n` robots over `regions` regions and an automaton of
    /// `states` states, if `W` words hold them.
    pub fn new(n: usize, regions: usize, states: usize) -> Option<Codec<W>> {
        let bits = |x: usize| usize::BITS - x.max(1).leading_zeros();
        let (region_bits, state_bits) = (bits(regions), bits(states));
        (n as u64 * region_bits as u64 + state_bits as u64 <= 64 * W as u64).then_some(Codec {
            n,
            region_bits,
            state_bits,
        })
    }

    /// The words of a state.
    pub fn encode(&self, regions: &[u16], b: u32) -> [u64; W] {
        let mut key = [0u64; W];
        for (i, &r) in regions.iter().enumerate() {
            put(
                &mut key,
                i as u32 * self.region_bits,
                self.region_bits,
                r as u64,
            );
        }
        let at = self.n as u32 * self.region_bits;
        put(&mut key, at, self.state_bits, b as u64);
        key
    }

    /// The regions (into `out`) and automaton state of a state's words.
    pub fn decode(&self, key: &[u64; W], out: &mut [u16]) -> u32 {
        for (i, o) in out.iter_mut().enumerate().take(self.n) {
            *o = get(key, i as u32 * self.region_bits, self.region_bits) as u16;
        }
        get(key, self.n as u32 * self.region_bits, self.state_bits) as u32
    }
}
pub(super) const DEAD: u64 = u64::MAX;
/// A node's identity in the table: its word, then entry and phase.
#[derive(Clone, Copy, Debug)]
pub(super) struct Slot<const W: usize> {
    pub(super) key: [u64; W],
    pub(super) tag: u32,
    pub(super) id: u32,
    /// The node's objective, to reject worse offers without reading it.
    pub(super) g: u64,
}
pub(super) fn tag(entry: u32, phase: Phase) -> u32 {
    if phase == Phase::Prefix {
        NONE
    } else {
        entry | (phase as u32) << 30
    }
}
pub(super) struct Table<const W: usize> {
    pub(super) nodes: Vec<Node<W>>,
    pub(super) index: hashbrown::HashTable<Slot<W>>,
}
pub(super) fn slot_hash<const W: usize>(key: &[u64; W], tag: u32) -> u64 {
    let mut h = rustc_hash::FxHasher::default();
    key.hash(&mut h);
    tag.hash(&mut h);
    h.finish()
}
impl<const W: usize> Table<W> {
    pub(super) fn find(&self, key: &[u64; W], tag: u32) -> Option<&Slot<W>> {
        self.index
            .find(slot_hash(key, tag), |s| s.key == *key && s.tag == tag)
    }

    pub(super) fn set_g(&mut self, key: &[u64; W], tag: u32, g: u64) {
        if let Some(s) = self
            .index
            .find_mut(slot_hash(key, tag), |s| s.key == *key && s.tag == tag)
        {
            s.g = g;
        }
    }

    pub(super) fn insert(&mut self, node: Node<W>) -> u32 {
        let id = self.nodes.len() as u32;
        let tag = tag(node.entry, node.phase);
        self.nodes.push(node);
        self.index.insert_unique(
            slot_hash(&node.key, tag),
            Slot {
                key: node.key,
                tag,
                id,
                g: node.g,
            },
            |s| slot_hash(&s.key, s.tag),
        );
        id
    }

    pub(super) fn bytes(&self, partials: usize, queue: usize) -> u64 {
        (self.nodes.capacity() * std::mem::size_of::<Node<W>>()
            + self.index.capacity() * (std::mem::size_of::<Slot<W>>() + 1)
            + partials * std::mem::size_of::<Partial>()
            + queue * std::mem::size_of::<Queued>()) as u64
    }
}
