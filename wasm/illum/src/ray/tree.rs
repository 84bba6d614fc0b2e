//! The ray tree of one pixel as data (slide "Ray-Tracing: Rays & Ray Tree"): the primary ray
//! at the root, each node's reflected and transmitted rays as its (at most two) children, and
//! at each hit the shadow feelers towards the lights. Every node carries its kind, origin,
//! direction, the object hit and `t`, its local shading `I_d`, its weight (the product of the
//! `k_r`, `k_t` on the way down — never above 1, since each level's `k_d + k_r + k_t ≤ 1`) and
//! its contribution to the pixel: the contributions of all nodes add up to the pixel's
//! intensity.
//!
//! With depth fog each ray's light is `I' = f·I + (1 − f)·I_fog` over its own length; a node's
//! contribution is then `F·w·I_d + F_parent·w·(1 − f)·I_fog`, `F` the product of the `f` from
//! the root down to the node, which keeps the sum exact.

use super::shadow::Feeler;
use serde::Serialize;

/// The kinds of ray of the slides: primary, reflected, transmitted (the shadow feelers are
/// recorded per light at each hit).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, ts_rs::TS)]
#[serde(rename_all = "snake_case")]
pub enum RayKind {
    Primary,
    Reflected,
    Transmitted,
}

/// Where a ray hit.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct NodeHit {
    /// Index into the scene's objects.
    pub object: u32,
    pub material: String,
    pub t: f64,
    pub point: [f64; 3],
    /// The unit normal, turned to face the incoming ray (the `N` of the slides).
    pub normal: [f64; 3],
    /// The ray arrived on the surface's outer side.
    pub front: bool,
    /// The refractive indices the ray goes from and into, when the surface transmits.
    pub eta: Option<[f64; 2]>,
}

/// One light as seen from a hit point: its share of `I_d` and how its feelers went.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct LightSeen {
    /// Index into the scene's lights.
    pub light: u32,
    /// The light's diffuse and specular term at this point (0 where shadowed).
    pub term: [f64; 3],
    /// Light samples evaluated (n² for an area light).
    pub samples: u64,
    /// Feelers cast, and how many of them were blocked.
    pub feelers: u64,
    pub blocked: u64,
    /// The feelers themselves (at most [`MAX_FEELERS_SHOWN`]).
    pub shown: Vec<Feeler>,
    /// Why no feeler was cast, or why the feelers were left out, when so.
    pub note: Option<String>,
}

/// At most this many feelers of one light are kept per node.
pub const MAX_FEELERS_SHOWN: usize = 16;

/// A secondary ray that was not traced, and why.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct Stopped {
    pub kind: RayKind,
    pub reason: String,
}

/// One ray of the tree.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct RayNode {
    /// Pre-order index in the tree (the root is 0).
    pub id: u32,
    pub kind: RayKind,
    /// 0 for the primary ray, one more per reflection or transmission.
    pub depth: u32,
    pub origin: [f64; 3],
    /// Unit direction `u`.
    pub direction: [f64; 3],
    /// The product of the coefficients (`k_r` or `k_t` per level) from the pixel to this ray.
    pub weight: [f64; 3],
    pub hit: Option<NodeHit>,
    /// `I_d` at the hit (ambient plus every light's term), or the background for a miss.
    pub local: [f64; 3],
    pub lights: Vec<LightSeen>,
    /// The coefficients its children were weighted with at this hit (after Fresnel and total
    /// internal reflection).
    pub k_r: [f64; 3],
    pub k_t: [f64; 3],
    /// No refracted ray exists: the transmitted child runs along the mirror direction.
    pub total_internal_reflection: bool,
    /// The fog factor `f` over this ray's length (1 without fog).
    pub fog: f64,
    /// The light this ray brings back: `I = I_d + k_r·X_r + k_t·X_t`, fogged.
    pub radiance: [f64; 3],
    /// This node's share of the pixel (see the module comment).
    pub contribution: [f64; 3],
    pub stopped: Vec<Stopped>,
    pub children: Vec<RayNode>,
}

impl RayNode {
    pub fn new(
        kind: RayKind,
        depth: u32,
        origin: [f64; 3],
        direction: [f64; 3],
        weight: [f64; 3],
    ) -> RayNode {
        RayNode {
            id: 0,
            kind,
            depth,
            origin,
            direction,
            weight,
            hit: None,
            local: [0.0; 3],
            lights: Vec::new(),
            k_r: [0.0; 3],
            k_t: [0.0; 3],
            total_internal_reflection: false,
            fog: 1.0,
            radiance: [0.0; 3],
            contribution: [0.0; 3],
            stopped: Vec::new(),
            children: Vec::new(),
        }
    }

    /// Numbers the nodes in pre-order from `next` and fills in the contributions, given the
    /// product `above` of the fog factors of the rays above this one and the fog colour.
    pub fn finish(&mut self, next: &mut u32, above: f64, fog: [f64; 3]) {
        self.id = *next;
        *next += 1;
        let here = above * self.fog;
        self.contribution = std::array::from_fn(|c| {
            here * self.weight[c] * self.local[c]
                + above * self.weight[c] * (1.0 - self.fog) * fog[c]
        });
        for child in &mut self.children {
            child.finish(next, here, fog);
        }
    }

    /// Every node of the tree in pre-order.
    pub fn nodes(&self) -> Vec<&RayNode> {
        let mut out = vec![self];
        for c in &self.children {
            out.extend(c.nodes());
        }
        out
    }
}

/// One step of slide "Ray-Tracing: Basic Algorithm" for one pixel, in the slide's order: the
/// ray and its closest intersection (1), a shadow feeler per light (2), the reflected ray (3)
/// and the transparency ray (4) — each a whole recursive run of the same steps — and the sum
/// `I = I_d + k_r·X_r + k_t·X_t` once a node's children are done.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
#[serde(tag = "step", rename_all = "snake_case")]
pub enum AlgorithmStep {
    /// 1. Trace the ray of `node`, find its closest intersection (`hit` false: it leaves).
    Ray {
        node: u32,
        kind: RayKind,
        depth: u32,
        hit: bool,
    },
    /// 2. The shadow feeler of `node` towards scene light `light`; `shading += term`.
    Feeler {
        node: u32,
        light: u32,
        blocked: bool,
        term: [f64; 3],
        shading: [f64; 3],
    },
    /// 3. The surface reflects: the secondary ray `child`, or why it was not traced.
    Reflection {
        node: u32,
        k_r: [f64; 3],
        child: Option<u32>,
        stopped: Option<String>,
    },
    /// 4. The surface is transparent: the secondary ray `child` (along the mirror direction
    ///    at total internal reflection), or why it was not traced.
    Transparency {
        node: u32,
        k_t: [f64; 3],
        total_internal_reflection: bool,
        child: Option<u32>,
        stopped: Option<String>,
    },
    /// The node's light: `I = I_d + k_r·X_r + k_t·X_t` (fogged).
    Sum {
        node: u32,
        local: [f64; 3],
        radiance: [f64; 3],
    },
}

/// The algorithm's steps for the tree rooted at `node`, in the slide's order.
pub fn algorithm_steps(node: &RayNode) -> Vec<AlgorithmStep> {
    let mut out = vec![AlgorithmStep::Ray {
        node: node.id,
        kind: node.kind,
        depth: node.depth,
        hit: node.hit.is_some(),
    }];
    if node.hit.is_some() {
        let mut shading: [f64; 3] = std::array::from_fn(|c| {
            node.local[c] - node.lights.iter().map(|l| l.term[c]).sum::<f64>()
        });
        for l in &node.lights {
            shading = std::array::from_fn(|c| shading[c] + l.term[c]);
            out.push(AlgorithmStep::Feeler {
                node: node.id,
                light: l.light,
                blocked: l.feelers > 0 && l.blocked == l.feelers,
                term: l.term,
                shading,
            });
        }
        for (kind, k) in [
            (RayKind::Reflected, node.k_r),
            (RayKind::Transmitted, node.k_t),
        ] {
            let child = node.children.iter().find(|c| c.kind == kind);
            let stopped = node
                .stopped
                .iter()
                .find(|s| s.kind == kind)
                .map(|s| s.reason.clone());
            if child.is_none() && stopped.is_none() {
                continue;
            }
            let id = child.map(|c| c.id);
            out.push(match kind {
                RayKind::Reflected => AlgorithmStep::Reflection {
                    node: node.id,
                    k_r: k,
                    child: id,
                    stopped,
                },
                _ => AlgorithmStep::Transparency {
                    node: node.id,
                    k_t: k,
                    total_internal_reflection: node.total_internal_reflection,
                    child: id,
                    stopped,
                },
            });
            if let Some(c) = child {
                out.extend(algorithm_steps(c));
            }
        }
    }
    out.push(AlgorithmStep::Sum {
        node: node.id,
        local: node.local,
        radiance: node.radiance,
    });
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn contributions_add_up_to_the_radiance_with_fog() {
        // A root with local 0.5 and a reflected child (k_r = 0.4) with local 0.25, fog 0.8 and
        // 0.5 on the two rays, fog colour 1: the child's radiance 0.5·0.25 + 0.5 = 0.625; the
        // root's 0.8·(0.5 + 0.4·0.625) + 0.2 = 0.8.
        let mut child = RayNode::new(RayKind::Reflected, 1, [0.0; 3], [0.0, 0.0, 1.0], [0.4; 3]);
        child.local = [0.25; 3];
        child.fog = 0.5;
        let mut root = RayNode::new(RayKind::Primary, 0, [0.0; 3], [0.0, 0.0, 1.0], [1.0; 3]);
        root.local = [0.5; 3];
        root.fog = 0.8;
        root.children.push(child);
        let mut next = 0;
        root.finish(&mut next, 1.0, [1.0; 3]);
        let sum: f64 = root.nodes().iter().map(|n| n.contribution[0]).sum();
        assert!((sum - 0.8).abs() < 1e-15, "{sum}");
        assert_eq!((next, root.children[0].id), (2, 1));
        let steps = algorithm_steps(&root);
        // Ray, (no lights), sum for the miss-free root without a hit: its hit is None here.
        assert!(matches!(
            steps[0],
            AlgorithmStep::Ray {
                node: 0,
                hit: false,
                ..
            }
        ));
        assert!(matches!(
            steps.last(),
            Some(AlgorithmStep::Sum { node: 0, .. })
        ));
    }
}
