// Generated from the Rust types of the core by `cargo test -p illum --test suite generated`
// (ILLUM_WRITE_GENERATED=1 to rewrite). Do not edit: change the Rust type instead.

export type Kind = { "kind": "number", min: number, max: number, exclusive_min?: boolean, } | { "kind": "integer", min: number, max: number, } | { "kind": "boolean" } | { "kind": "choice", options: Array<string>, } | { "kind": "text", max_len: number, } | { "kind": "vector", len: number, min: number, max: number, nonzero?: boolean, } | { "kind": "colour", min: number, max: number, } | { "kind": "numbers", max_len: number, min: number, max: number, integer?: boolean, } | { "kind": "object", fields: Array<Field>, } | { "kind": "list", item: Kind, max_len: number, } | { "kind": "map", value: Kind, max_len: number, } | { "kind": "tagged", tag: string, variants: Array<Variant>, } | { "kind": "optional", inner: Kind, };

export type Field = { name: string, 
/**
 * The field must be given (it has no default).
 */
required?: boolean, } & ({ "kind": "number", min: number, max: number, exclusive_min?: boolean, } | { "kind": "integer", min: number, max: number, } | { "kind": "boolean" } | { "kind": "choice", options: Array<string>, } | { "kind": "text", max_len: number, } | { "kind": "vector", len: number, min: number, max: number, nonzero?: boolean, } | { "kind": "colour", min: number, max: number, } | { "kind": "numbers", max_len: number, min: number, max: number, integer?: boolean, } | { "kind": "object", fields: Array<Field>, } | { "kind": "list", item: Kind, max_len: number, } | { "kind": "map", value: Kind, max_len: number, } | { "kind": "tagged", tag: string, variants: Array<Variant>, } | { "kind": "optional", inner: Kind, });

export type Variant = { name: string, fields: Array<Field>, };

export type Rgb = number | [number, number, number];

export type Material = { ka: Rgb, kd: Rgb, ks: Rgb, ns: number, kr: Rgb, kt: Rgb, eta: number, 
/**
 * A medium whose Fresnel reflectance `W(θ)` replaces `k_s` (slide "Fresnel Specular
 * Reflection Coefficient"); `none` keeps the constant `k_s`.
 */
fresnel: Medium, 
/**
 * A solid checkerboard of two diffuse colours (`kd` and the checker's), for the ray
 * tracer's checkered floor; `null` for none. The polygon renderer draws `kd` throughout.
 */
checker: Checker | null, };

export type Specular = "blinn" | "phong";

export type Medium = "none" | "glass" | "water" | "diamond" | "gold" | "silver" | "aluminium" | "copper";

export type ShadeWork = { 
/**
 * Light samples evaluated (one per light, n² per area light).
 */
light_samples: number, 
/**
 * Shadow feelers asked for.
 */
shadow_feelers: number, 
/**
 * Area-light samples whose feeler was left out because the whole light was known to be
 * visible or hidden.
 */
feelers_saved: number, };

export type Fit = { 
/**
 * The Phong exponent n.
 */
phong_ns: number, 
/**
 * The fitted Blinn exponent n' and the RMSE of `(N·H)^n'` against `(V·R)^n` over the lit
 * samples.
 */
blinn_ns: number, rmse: number, 
/**
 * The classic rule: `4n` and its RMSE.
 */
classic_ns: number, classic_rmse: number, 
/**
 * The same exponent `n` unchanged, and its RMSE.
 */
same_rmse: number, 
/**
 * `n'/n` (4 for the classic rule; 0 when n = 0).
 */
factor: number, 
/**
 * Lit samples compared.
 */
samples: number, };

export type Light = { "type": "directional", direction: [number, number, number], intensity: Rgb, } | { "type": "point", position: [number, number, number], intensity: Rgb, attenuation: Attenuation, } | { "type": "spot", position: [number, number, number], direction: [number, number, number], intensity: Rgb, 
/**
 * Warn's exponent p: large for a tight beam.
 */
exponent: number, 
/**
 * Half-angle of the cone in degrees.
 */
cutoff_deg: number, attenuation: Attenuation, } | { "type": "area", corner: [number, number, number], u: [number, number, number], v: [number, number, number], intensity: Rgb, samples: number, sampling: Sampling, };

export type Attenuation = [number, number, number];

export type Sampling = "stratified" | "random" | "regular";

export type Label = { text: string, x: number, y: number, colour: string, };

export type BallStats = { 
/**
 * The material's largest `k_d`, `k_s` channel and its `n_s`.
 */
kd: number, ks: number, ns: number, specular: Specular, fresnel: Medium, 
/**
 * The largest channel of the intensity over the sphere, and the mean intensity (mean of the
 * channels) over it.
 */
peak: number, mean: number, 
/**
 * The largest channel of the specular term alone.
 */
peak_specular: number, 
/**
 * Pixels where the specular term is at least half its peak: the highlight's area (0 when the
 * peak is below one 8-bit step, 1/255, so an invisible highlight has no area).
 */
highlight_pixels: number, covered_pixels: number, 
/**
 * Pixels with a channel above 1 (clipped when shown clamped).
 */
clipped_pixels: number, 
/**
 * Passes this sphere's plan left out.
 */
skipped: Array<Skipped>, };

export type Checker = { kd: Rgb, size: number, };

export type Camera = { position: [number, number, number], look_at: [number, number, number], up: [number, number, number], fov_deg: number, near: number, };

export type Shading = "flat" | "gouraud" | "phong" | "exact";

export type Options = { 
/**
 * Skip triangles whose front faces away from the camera. When off they are drawn with their
 * normals as they are, so a light in front of the camera leaves them at the ambient level.
 */
cull_back_faces: boolean, };

export type RasterStats = { triangles: number, 
/**
 * Zero-area triangles (in view space), skipped.
 */
degenerate: number, back_facing_culled: number, 
/**
 * Triangles entirely behind the near plane, skipped.
 */
behind_near: number, 
/**
 * Triangles cut by the near plane.
 */
near_clipped: number, 
/**
 * Pixel centres covered (before the depth test).
 */
fragments: number, depth_rejected: number, 
/**
 * Evaluations of the illumination model per polygon (flat), vertex (Gouraud) and pixel
 * (Phong, exact).
 */
polygon_shadings: number, vertex_shadings: number, pixel_shadings: number, };

export type GouraudVertex = { x: number, y: number, i: number, };

export type Evaluation = "direct" | "incremental";

export type GouraudPixel = { x: number, y: number, i: number, };

export type EdgeTerms = { 
/**
 * Vertex indices (into [`Trace::vertices`]) of endpoints 1 and 2.
 */
edge: [number, number], y1: number, y2: number, i1: number, i2: number, 
/**
 * `(y_s − y_2)/(y_1 − y_2)`, the weight of `I_1`.
 */
w1: number, 
/**
 * `(y_1 − y_s)/(y_1 − y_2)`, the weight of `I_2`.
 */
w2: number, 
/**
 * The crossing `x_4` (or `x_5`).
 */
x: number, 
/**
 * The intensity used: `w1·I1 + w2·I2` (direct) or the previous scanline's value plus
 * `delta_i` (incremental, when `stepped`).
 */
i: number, 
/**
 * The direct value `w1·I1 + w2·I2`, for comparison.
 */
i_direct: number, 
/**
 * The per-scanline increment `ΔI = (I_1 − I_2)/(y_1 − y_2)` (y growing downwards).
 */
delta_i: number, 
/**
 * True when `i` was stepped from the previous scanline rather than computed directly.
 */
stepped: boolean, };

export type PixelTerms = { x: number, 
/**
 * The pixel centre `x_p = x + ½`.
 */
xp: number, 
/**
 * `(x_5 − x_p)/(x_5 − x_4)`, the weight of `I_4`.
 */
w4: number, 
/**
 * `(x_p − x_4)/(x_5 − x_4)`, the weight of `I_5`.
 */
w5: number, 
/**
 * The intensity written (direct or incremental).
 */
i: number, 
/**
 * The direct `w4·I4 + w5·I5` (from the direct `I_4`, `I_5`), for comparison.
 */
i_direct: number, 
/**
 * The largest `|incremental − direct|` of every edge value and pixel computed so far, this
 * pixel included (0 for direct evaluation).
 */
worst_so_far: number, };

export type ScanlineTerms = { row: number, 
/**
 * The scanline's centre `y_s = row + ½` (the slide's `y_4 = y_5`).
 */
ys: number, 
/**
 * Left crossing, point 4.
 */
i4: EdgeTerms, 
/**
 * Right crossing, point 5.
 */
i5: EdgeTerms, 
/**
 * `ΔI_p = (I_5 − I_4)/(x_5 − x_4)`, the per-pixel increment (0 when `x_5 = x_4`).
 */
delta_ip: number, 
/**
 * The largest `|incremental − direct|` so far, after this scanline's `I_4` and `I_5`.
 */
worst_so_far: number, 
/**
 * The covered pixels, left to right (possibly none).
 */
pixels: Array<PixelTerms>, };

export type GouraudTrace = { evaluation: Evaluation, vertices: [GouraudVertex, GouraudVertex, GouraudVertex], scanlines: Array<ScanlineTerms>, };

export type Gouraud = { 
/**
 * Covered pixels in scanline order (top to bottom, left to right).
 */
pixels: Array<GouraudPixel>, 
/**
 * Guaranteed bound on `|I_incremental − I_direct|` over all pixels (see
 * [`incremental_bound`]); 0 for direct evaluation.
 */
bound: number, 
/**
 * The step trace, when asked for.
 */
trace: GouraudTrace | null, };

export type NormalVertex = { x: number, y: number, n: [number, number, number], };

export type NormalPixel = { x: number, xp: number, 
/**
 * `(x_5 − x_p)/(x_5 − x_4) · N_4 + (x_p − x_4)/(x_5 − x_4) · N_5`.
 */
n: [number, number, number], 
/**
 * `|N|`: below 1 between unit vertex normals that differ, the reason for renormalising.
 */
length: number, 
/**
 * `N/|N|` (zero when `N` is zero: opposite normals that cancel).
 */
unit: [number, number, number], 
/**
 * `|N/|N||`: 1 after renormalising, 0 where the normals cancelled.
 */
unit_length: number, 
/**
 * The model with `unit` (ambient only where `unit` is zero); for a coloured illumination
 * its luminance.
 */
i: number, };

export type NormalScanline = { row: number, ys: number, x4: number, x5: number, 
/**
 * Vertex indices of the edges crossed at points 4 and 5 (upper endpoint first).
 */
edge4: [number, number], edge5: [number, number], n4: [number, number, number], n5: [number, number, number], pixels: Array<NormalPixel>, };

export type Kink = { 
/**
 * Screen x of the kink (pixel-centre coordinates: column `k` is at `k + ½`).
 */
x: number, 
/**
 * The slope after the kink minus the slope before it, in intensity per pixel.
 */
jump: number, };

export type Profile = { row: number, width: number, 
/**
 * `I(x)` per column, `None` where nothing was drawn.
 */
intensity: Array<number | null>, 
/**
 * `dI/dx` per column, `None` where nothing was drawn (see [`scanline`] for the stencil).
 */
derivative: Array<number | null>, 
/**
 * The covered runs `[begin, end)` of the row, left to right.
 */
spans: Array<[number, number]>, 
/**
 * The slope jumps, left to right.
 */
kinks: Array<Kink>, };

export type Skipped = { pass: string, reason: string, };

export type Scene = { camera: Camera, 
/**
 * The ambient intensity `I_a` (grey or RGB).
 */
ambient: Rgb, 
/**
 * The specular term of the model: `blinn` (N·H)^n_s or `phong` (V·R)^n_s.
 */
specular: Specular, lights: Array<Light>, 
/**
 * The materials by name: the model's coefficients and their surface detail (textures,
 * bump, environment; see [`detail`]).
 */
materials: { [key in string]: SceneMaterial }, objects: Array<Object>, 
/**
 * Depth fog (an atmospheric effect of "Other Aspects"), none by default.
 */
fog: Fog | null, 
/**
 * How intensities above 1 are shown.
 */
tone: Tone, };

export type Object = { "type": "sphere", center: [number, number, number], radius: number, material: string, tessellation: number, normals: Normals, } | { "type": "mesh", positions: Array<number>, indices: Array<number>, material: string, } | { "type": "teapot", tessellation: number, normals: Normals, material: string, } | { "type": "cylinder", base: [number, number, number], radius: number, height: number, tessellation: number, caps: boolean, normals: Normals, material: string, } | { "type": "plane", point: [number, number, number], normal: [number, number, number], size: number, tessellation: number, material: string, } | { "type": "box", min: [number, number, number], max: [number, number, number], material: string, } | { "type": "cone", base: [number, number, number], radius: number, height: number, tessellation: number, caps: boolean, material: string, };

export type Normals = "surface" | "averaged";

export type Fog = { colour: Rgb, density: number, };

export type MeshKind = "teapot" | "sphere" | "cylinder";

export type Framing = "square" | "wide";

export type PolygonMaterial = { ka: Rgb, kd: Rgb, ks: Rgb, 
/**
 * The specular exponent n.
 */
ns: number, };

export type Illumination = { 
/**
 * The ambient intensity `I_a`.
 */
ia: Rgb, material: PolygonMaterial, lights: Array<Light>, };

export type PolygonScene = { mesh: MeshKind, 
/**
 * Teapot: quads per patch side (1 ..= 64, default 10 → 6,320 triangles). Sphere: slices
 * (3 ..= 1024, stacks = slices/2, default 16). Cylinder: segments (3 ..= 1024, default 16).
 */
tessellation: number | null, normals: Normals, shading: Shading, 
/**
 * The camera; absent, the mesh kind's own framing ([`PolygonScene::framing`]).
 */
camera: Camera | null, 
/**
 * Which of the mesh kind's framings an absent camera takes.
 */
framing: Framing, illumination: Illumination, cull_back_faces: boolean, };

export type LambertSphere = { 
/**
 * Ambient reflection coefficient k_a ∈ [0, 1].
 */
ka: number, 
/**
 * Ambient intensity I_a ∈ [0, 4].
 */
ia: number, 
/**
 * Diffuse reflection coefficient k_d ∈ [0, 1].
 */
kd: number, 
/**
 * Light intensity I_l ∈ [0, 4].
 */
il: number, 
/**
 * Direction from the surface towards the light; any non-zero length.
 */
light: [number, number, number], 
/**
 * n for n × n samples per pixel, 1 ..= 256.
 */
samples: number, };

export type LambertWork = { 
/**
 * Samples that hit the sphere and were shaded.
 */
shaded_samples: number, 
/**
 * Diffuse terms evaluated (0 when the plan skipped the diffuse pass).
 */
diffuse_evaluations: number, };

export type LambertStats = { width: number, height: number, samples_per_pixel: number, work: LambertWork, skipped: Array<Skipped>, };

export type Rows = { begin: number, end: number, };

export type Tone = "clamp" | "reinhard";

export type Point = { setting: number, 
/**
 * Mean wall-clock seconds of one evaluation at this setting.
 */
seconds: number, error: number, };

export type Curve = { name: string, knob: string, reference: string, metric: Metric, points: Array<Point>, 
/**
 * Least-squares slope of log(error) against log(setting): the observed order of convergence
 * (negative when the error falls). `None` with fewer than two points of positive error.
 */
order: number | null, };

export type Metric = "rmse" | "max_abs" | "relative";

export type Screen = { width: number, height: number, rows?: Rows | null, };

export type CacheUse = { built: number, reused: number, };

export type ExperimentStep = { curve: Curve, done: boolean, };

export type ExperimentInfo = { name: string, knob: string, reference: string, settings: Array<number>, };

export type EntryInfo = { name: string, about: string, defaults: Record<string, unknown>, spec: Kind, images: Array<string>, bands: boolean, };

export type Listing = { scenes: Array<EntryInfo>, traces: Array<EntryInfo>, experiments: Array<ExperimentInfo>, };

export type PolygonStats = { shading: Shading, tessellation: number, 
/**
 * Triangles of the mesh.
 */
triangles: number, work: RasterStats, skipped: Array<Skipped>, };

export type ShadingCompare = { scene: PolygonScene, methods: Array<Shading>, 
/**
 * A difference of `1/gain` shows at full colour.
 */
gain: number, };

export type MethodStats = { shading: Shading, 
/**
 * Against the exact-normal reference, over the covered pixels
 * ([`crate::measure::compare::covered_rmse`]).
 */
rmse: number, 
/**
 * The brightest covered pixel ([`crate::raster::Frame::peak`]).
 */
peak: number, ms: number, covered_pixels: number, stats: RasterStats, };

export type CompareStats = { reference_ms: number, 
/**
 * The brightest covered pixel of the exact-normal reference.
 */
reference_peak: number, triangles: number, methods: Array<MethodStats>, };

export type SceneFile = { scene: Scene, shading: Shading, cull_back_faces: boolean, };

export type SceneFileStats = { shading: Shading, objects: number, 
/**
 * Triangles of all tessellations.
 */
triangles: number, work: RasterStats, skipped: Array<Skipped>, };

export type GouraudRequest = { tri: [GouraudVertex, GouraudVertex, GouraudVertex], width: number, height: number, evaluation: Evaluation, };

export type NormalsRequest = { tri: [NormalVertex, NormalVertex, NormalVertex], width: number, height: number, illumination: Illumination, };

export type ProfileRequest = { scene: PolygonScene, width: number, height: number, row: number, min_jump: number, };

export type LambertLight = { width: number, height: number, x: number, y: number, };

export type HighlightLight = { scene: PolygonScene, width: number, height: number, x: number, y: number, };

export type LightAnswer = { 
/**
 * Whether the pixel shows a surface (otherwise `light` is null: keep the light as it is).
 */
hit: boolean, light: [number, number, number] | null, 
/**
 * The surface point and its unit normal under the pixel.
 */
point: [number, number, number] | null, normal: [number, number, number] | null, };

export type TessellationRequest = { scene: PolygonScene, };

export type MeshData = { positions: Array<number>, normals: Array<number>, indices: Array<number>, };

export type Counts = { 
/**
 * Ray-sphere tests (objects, not bounding spheres).
 */
sphere: number, 
/**
 * Ray-plane solutions `s = −(D + N·P_0)/(N·u)` (planes, and polygons past the front-face
 * selection).
 */
plane: number, 
/**
 * Inside-outside tests of a plane hit against a polygon's edges.
 */
inside_outside: number, 
/**
 * Ray-triangle tests (watertight or Möller–Trumbore).
 */
triangle: number, 
/**
 * Slab tests against axis-aligned boxes (objects and bounding boxes).
 */
aabb: number, 
/**
 * Bounding-sphere tests.
 */
bounding_sphere: number, 
/**
 * Ray-quadric solutions.
 */
quadric: number, 
/**
 * CSG operator nodes whose interval lists were combined.
 */
csg_node: number, 
/**
 * Bézier patches searched.
 */
patch: number, 
/**
 * Bounding-box tests of (sub-)patches during the patch search.
 */
patch_box: number, 
/**
 * Newton iterations on patches.
 */
newton_iteration: number, 
/**
 * Newton starts that did not converge inside their sub-patch and were subdivided instead.
 */
newton_fallback: number, 
/**
 * Faces or triangles not tested because the ray missed the bounding sphere.
 */
saved_by_bounding_sphere: number, 
/**
 * Faces not tested because they face away from the ray (`u·N ≥ 0`).
 */
saved_by_front_face: number, 
/**
 * Sub-trees, patches or triangles not tested because the ray missed their bounding box.
 */
saved_by_bounding_box: number, 
/**
 * CSG right operands not evaluated because the left one already decided the result (an
 * empty left side of an intersection or a difference).
 */
saved_by_csg_short_circuit: number, 
/**
 * Slab tests of the bounding boxes of acceleration-structure nodes (BVH children, octree
 * nodes), see [`super::accel`]; a BVH packet's interval test of a box counts once for the
 * packet.
 */
node_box: number, 
/**
 * Cells of a regular grid or leaves of an octree that a traversal stepped through.
 */
cell: number, };

export type TraceOptions = { 
/**
 * Deepest secondary ray (0: primary rays only).
 */
max_depth: number, 
/**
 * Secondary rays whose weight is below this in every channel are not traced.
 */
cutoff: number, shadows: boolean, reflection: boolean, refraction: boolean, 
/**
 * Split the transmitted light by the exact Fresnel reflectance at `η`.
 */
fresnel: boolean, 
/**
 * n for n × n samples per pixel (1: through the pixel centre).
 */
samples: number, sampling: Supersampling, seed: number, 
/**
 * Progressive frames: one traced sample per `block × block` pixels.
 */
block: number, 
/**
 * What a ray that hits nothing brings (without fog).
 */
background: Rgb, };

export type TraceWork = { 
/**
 * Rays by kind (shadow: feelers, including the whole-light test's corner feelers).
 */
primary: number, shadow: number, reflection: number, refraction: number, 
/**
 * Secondary rays not traced: weight below the cutoff, or past the depth limit.
 */
cut_off: number, depth_limited: number, total_internal_reflections: number, 
/**
 * Light samples evaluated, and area-light feelers saved by a whole-light verdict.
 */
light_samples: number, feelers_saved: number, 
/**
 * Pixels with a channel above 1 (clipped unless the tone mapping keeps them).
 */
clipped_pixels: number, 
/**
 * Ray-sphere tests (objects, not bounding spheres).
 */
sphere: number, 
/**
 * Ray-plane solutions `s = −(D + N·P_0)/(N·u)` (planes, and polygons past the front-face
 * selection).
 */
plane: number, 
/**
 * Inside-outside tests of a plane hit against a polygon's edges.
 */
inside_outside: number, 
/**
 * Ray-triangle tests (watertight or Möller–Trumbore).
 */
triangle: number, 
/**
 * Slab tests against axis-aligned boxes (objects and bounding boxes).
 */
aabb: number, 
/**
 * Bounding-sphere tests.
 */
bounding_sphere: number, 
/**
 * Ray-quadric solutions.
 */
quadric: number, 
/**
 * CSG operator nodes whose interval lists were combined.
 */
csg_node: number, 
/**
 * Bézier patches searched.
 */
patch: number, 
/**
 * Bounding-box tests of (sub-)patches during the patch search.
 */
patch_box: number, 
/**
 * Newton iterations on patches.
 */
newton_iteration: number, 
/**
 * Newton starts that did not converge inside their sub-patch and were subdivided instead.
 */
newton_fallback: number, 
/**
 * Faces or triangles not tested because the ray missed the bounding sphere.
 */
saved_by_bounding_sphere: number, 
/**
 * Faces not tested because they face away from the ray (`u·N ≥ 0`).
 */
saved_by_front_face: number, 
/**
 * Sub-trees, patches or triangles not tested because the ray missed their bounding box.
 */
saved_by_bounding_box: number, 
/**
 * CSG right operands not evaluated because the left one already decided the result (an
 * empty left side of an intersection or a difference).
 */
saved_by_csg_short_circuit: number, 
/**
 * Slab tests of the bounding boxes of acceleration-structure nodes (BVH children, octree
 * nodes), see [`super::accel`]; a BVH packet's interval test of a box counts once for the
 * packet.
 */
node_box: number, 
/**
 * Cells of a regular grid or leaves of an octree that a traversal stepped through.
 */
cell: number, };

export type Supersampling = "regular" | "jittered";

export type Normalised = { material: string, 
/**
 * The largest per-channel sum before scaling.
 */
sum: number, };

export type Feeler = { 
/**
 * The feeler's start (`P` moved off the surface).
 */
origin: [number, number, number], 
/**
 * The light's position (or, for a directional light, a point far along `L`).
 */
target: [number, number, number], blocked: boolean, 
/**
 * The first object hit with `0 < s < 1`, and its `s`.
 */
blocker: number | null, s: number | null, };

export type RayKind = "primary" | "reflected" | "transmitted";

export type NodeHit = { 
/**
 * Index into the scene's objects.
 */
object: number, material: string, t: number, point: [number, number, number], 
/**
 * The unit normal, turned to face the incoming ray (the `N` of the slides).
 */
normal: [number, number, number], 
/**
 * The ray arrived on the surface's outer side.
 */
front: boolean, 
/**
 * The refractive indices the ray goes from and into, when the surface transmits.
 */
eta: [number, number] | null, };

export type LightSeen = { 
/**
 * Index into the scene's lights.
 */
light: number, 
/**
 * The light's diffuse and specular term at this point (0 where shadowed).
 */
term: [number, number, number], 
/**
 * Light samples evaluated (n² for an area light).
 */
samples: number, 
/**
 * Feelers cast, and how many of them were blocked.
 */
feelers: number, blocked: number, 
/**
 * The feelers themselves (at most [`MAX_FEELERS_SHOWN`]).
 */
shown: Array<Feeler>, 
/**
 * Why no feeler was cast, or why the feelers were left out, when so.
 */
note: string | null, };

export type Stopped = { kind: RayKind, reason: string, };

export type RayNode = { 
/**
 * Pre-order index in the tree (the root is 0).
 */
id: number, kind: RayKind, 
/**
 * 0 for the primary ray, one more per reflection or transmission.
 */
depth: number, origin: [number, number, number], 
/**
 * Unit direction `u`.
 */
direction: [number, number, number], 
/**
 * The product of the coefficients (`k_r` or `k_t` per level) from the pixel to this ray.
 */
weight: [number, number, number], hit: NodeHit | null, 
/**
 * `I_d` at the hit (ambient plus every light's term), or the background for a miss.
 */
local: [number, number, number], lights: Array<LightSeen>, 
/**
 * The coefficients its children were weighted with at this hit (after Fresnel and total
 * internal reflection).
 */
k_r: [number, number, number], k_t: [number, number, number], 
/**
 * No refracted ray exists: the transmitted child runs along the mirror direction.
 */
total_internal_reflection: boolean, 
/**
 * The fog factor `f` over this ray's length (1 without fog).
 */
fog: number, 
/**
 * The light this ray brings back: `I = I_d + k_r·X_r + k_t·X_t`, fogged.
 */
radiance: [number, number, number], 
/**
 * This node's share of the pixel (see the module comment).
 */
contribution: [number, number, number], stopped: Array<Stopped>, children: Array<RayNode>, };

export type AlgorithmStep = { "step": "ray", node: number, kind: RayKind, depth: number, hit: boolean, } | { "step": "feeler", node: number, light: number, blocked: boolean, term: [number, number, number], shading: [number, number, number], } | { "step": "reflection", node: number, k_r: [number, number, number], child: number | null, stopped: string | null, } | { "step": "transparency", node: number, k_t: [number, number, number], total_internal_reflection: boolean, child: number | null, stopped: string | null, } | { "step": "sum", node: number, local: [number, number, number], radiance: [number, number, number], };

export type SideView = { 
/**
 * The view plane: its origin (the eye) and its unit axes in world coordinates.
 */
origin: [number, number, number], across: [number, number, number], up: [number, number, number], shapes: Array<SideShape>, lights: Array<SideLight>, rays: Array<SideRay>, feelers: Array<SideFeeler>, 
/**
 * `[x_min, y_min, x_max, y_max]` of everything drawn.
 */
bounds: [number, number, number, number], };

export type SideShape = { object: number, 
/**
 * A circle (`radius > 0`) or else the outline.
 */
centre: [number, number], radius: number, outline: Array<[number, number]>, };

export type SideLight = { light: number, at: [number, number] | null, outline: Array<[number, number]>, direction: [number, number] | null, };

export type SideRay = { node: number, kind: RayKind, from: [number, number], to: [number, number], hit: boolean, };

export type SideFeeler = { node: number, light: number, from: [number, number], to: [number, number], blocked: boolean, };

export type DiagramSlide = "diffuse" | "shadow" | "shading" | "reflection" | "reflection_ray" | "transparency" | "transparency_ray";

export type DiagramRequest = { slide: DiagramSlide, eye: [number, number] | null, aim: [number, number] | null, light: [number, number] | null, 
/**
 * The glass ball's refractive index.
 */
eta: number, };

export type DiagramShape = { 
/**
 * `floor`, `opaque` or `glass`.
 */
role: string, 
/**
 * A circle's centre and radius, or for the floor its two ends and radius 0.
 */
centre: [number, number], radius: number, ends: [[number, number], [number, number]] | null, };

export type Occluded = { object: number, s_in: number, s_out: number, };

export type DiagramHit = { 
/**
 * The tree node whose ray hit here.
 */
node: number, point: [number, number], 
/**
 * Unit vectors: the normal facing the ray, towards the ray's origin, towards the light,
 * halfway, the mirror direction `R = u − 2(u·N)N` and the transmitted `T` if any.
 */
n: [number, number], v: [number, number], l: [number, number], h: [number, number] | null, r: [number, number], t: [number, number] | null, 
/**
 * Angle of incidence (between N and V), of reflection (N, R) and of refraction, degrees.
 */
theta_i: number, theta_reflect: number, theta_t: number | null, 
/**
 * The indices `η_i`, `η_r` at a transparent surface, its critical angle when the ray leaves
 * the denser medium, and whether this ray is past it.
 */
eta: [number, number] | null, critical: number | null, total_internal_reflection: boolean, 
/**
 * The shadow feeler to the light and where it runs inside objects; the light counts only
 * if no range lies in `0 < s < 1`.
 */
feeler: [[number, number], [number, number]], occluded: Array<Occluded>, light_visible: boolean, 
/**
 * The local terms (grey): `k_a I_a`, `k_d (N·L)`, `k_s (H·N)^{n_s}` (0 where shadowed),
 * and the dot products they use.
 */
ambient: number, diffuse: number, specular: number, n_dot_l: number, h_dot_n: number, };

export type Diagram = { slide: DiagramSlide, eye: [number, number], aim: [number, number], light: [number, number], shapes: Array<DiagramShape>, 
/**
 * The materials' coefficients of the glass ball, the opaque ball and the floor, in the
 * order of `shapes`: `[k_a, k_d, k_s, n_s, k_r, k_t]`.
 */
coefficients: Array<[number, number, number, number, number, number]>, tree: RayNode, hits: Array<DiagramHit>, 
/**
 * The box `[x_min, z_min, x_max, z_max]` worth showing.
 */
bounds: [number, number, number, number], };

export type FillRule = "even_odd" | "non_zero";

export type PolygonStep = { "kind": "front_face", n_dot_u: number, kept: boolean, } | { "kind": "plane", numerator: number, n_dot_u: number, s: number | null, point: [number, number, number] | null, 
/**
 * Whether `s` lies in the ray's open interval.
 */
in_range: boolean, } | { "kind": "project", dropped_axis: number, point: [number, number], } | { "kind": "edge", edge: number, from: [number, number], to: [number, number], 
/**
 * One endpoint strictly above the point, the other at or below (half-open rule).
 */
straddles: boolean, 
/**
 * `(upper − lower) × (p − lower)`: > 0 puts the crossing right of the point, 0 on it.
 */
orientation: number | null, 
/**
 * Where the edge crosses the test ray's line (for drawing).
 */
crossing_x: number | null, crosses: boolean, 
/**
 * The point lies exactly on this edge (orientation 0 while straddling).
 */
on_edge: boolean, 
/**
 * +1 for an upward edge, −1 downward, 0 when it does not cross.
 */
direction: number, crossings: number, winding: number, } | { "kind": "verdict", rule: FillRule, crossings: number, winding: number, inside: boolean, crossed: Array<number>, };

export type LeakMesh = "tetrahedron" | "cube" | "icosphere";

export type LeakPrecision = "f32" | "f64";

export type LeakParams = { mesh: LeakMesh, precision: LeakPrecision, 
/**
 * Points aimed at per edge, besides its midpoint, `[0, 64]`.
 */
points_per_edge: number, 
/**
 * Rays per aimed point (different jittered origins), `[1, 16]`.
 */
rays_per_point: number, seed: number, };

export type Crossings = { 
/**
 * Rays crossing fewer than twice.
 */
leaks: number, 
/**
 * Rays crossing more than twice.
 */
double_hits: number, };

export type FailedRay = { origin: [number, number, number], direction: [number, number, number], 
/**
 * How many triangles the test hit (2 is right).
 */
crossings: number, };

export type LeakReport = { rays: number, triangles: number, watertight: Crossings, moller_trumbore: Crossings, 
/**
 * Up to 16 rays Möller–Trumbore got wrong.
 */
moller_trumbore_failures: Array<FailedRay>, };

export type PrecisionParams = { 
/**
 * The sphere's radius `r`, in `[10⁻³, 10³]`.
 */
radius: number, 
/**
 * The distances `D` from the ray origin to the centre, each in `[2r, 10⁸]`, at most 64.
 */
distances: Array<number>, 
/**
 * Rays per distance, `[1, 100000]`.
 */
rays: number, seed: number, };

export type MethodError = { 
/**
 * Rays whose hit-or-miss verdict differs from the reference (outside the grazing band).
 */
wrong_verdicts: number, 
/**
 * Largest `|t − t_ref| / t_ref` of the near root over the rays both hit.
 */
max_relative_error: number, 
/**
 * The RMS of the same.
 */
rms_relative_error: number, };

export type PrecisionPoint = { distance: number, 
/**
 * Rays outside the grazing band (the ones counted).
 */
rays: number, naive: MethodError, stable: MethodError, };

export type RayTrace = { scene: Scene, options: TraceOptions, };

export type RayTraceStats = { objects: number, lights: number, 
/**
 * n of the n × n samples per pixel, and the progressive block side.
 */
samples: number, block: number, work: TraceWork, skipped: Array<Skipped>, 
/**
 * Materials whose `k_d + k_r + k_t` exceeded 1 and were scaled to 1.
 */
normalised: Array<Normalised>, };

export type GlobalIllumination = { scene: Scene, options: TraceOptions, paths: number, 
/**
 * A difference of `1/gain` shows at full colour.
 */
gain: number, };

export type GlobalWork = { whitted_rays: number, whitted_shadow: number, paths: number, 
/**
 * Bounces of the paths (diffuse and mirror reflections, transmissions).
 */
path_bounces: number, path_shadow: number, };

export type GlobalStats = { paths: number, work: GlobalWork, skipped: Array<Skipped>, };

export type RayTreeRequest = { scene: Scene, options: TraceOptions, width: number, height: number, x: number, y: number, };

export type RayTreeAnswer = { pixel: [number, number], tree: RayNode, steps: Array<AlgorithmStep>, side: SideView, nodes: number, depth: number, work: TraceWork, };

export type LightDrag = { scene: Scene, width: number, height: number, x: number, y: number, light: number, };

export type LightMoved = { light: Light | null, point: [number, number, number] | null, };

export type SurfaceKind = "lens" | "dice" | "ellipsoid" | "paraboloid" | "hyperboloid" | "teapot";

export type Surfaces = { surface: SurfaceKind, 
/**
 * The patch root finder's tolerance (the teapot), a fraction of the patch size.
 */
tolerance: number, options: TraceOptions, };

export type SurfacesStats = { surface: SurfaceKind, 
/**
 * What the heat map counts: Newton iterations (teapot) or intersection tests.
 */
heat: string, 
/**
 * The count that shows white (the same in every band: a fixed scale).
 */
heat_max: number, work: TraceWork, skipped: Array<Skipped>, };

export type PolyhedronKind = "cube" | "dodecahedron";

export type PolyhedronScene = { shape: PolyhedronKind, 
/**
 * Reject rays that miss the bounding sphere before any face is tested (slide 59).
 */
bounding_sphere: boolean, 
/**
 * Test only faces with `u·N < 0` (slide 60).
 */
front_faces: boolean, };

export type PolyhedronStats = { faces: number, work: TraceWork, skipped: Array<Skipped>, };

export type PrecisionImage = { radius: number, distance: number, };

export type PrecisionWork = { naive_wrong_verdicts: number, stable_wrong_verdicts: number, 
/**
 * Pixels whose shade differs from the reference's by more than 1/64.
 */
naive_speckles: number, stable_speckles: number, };

export type PrecisionStats = { work: PrecisionWork, };

export type InsideOutsideRequest = { point: [number, number], rule: FillRule, polygon: Array<[number, number]>, };

export type InsideOutside = { 
/**
 * The polygon and the point in the projection the test works in.
 */
polygon: Array<[number, number]>, point: [number, number], steps: Array<PolygonStep>, inside: boolean, };

export type LeakView = { report: LeakReport, edges: Array<[[number, number], [number, number]]>, failures: Array<[number, number]>, };

export type Structure = "none" | "bvh" | "grid" | "octree";

export type Choice = { structure: Structure, primitives: number, crossover: number, 
/**
 * Empty when a structure is built; otherwise the skipped acceleration pass with its reason.
 */
skipped: Array<Skipped>, };

export type Pick = "plan" | "none" | "bvh" | "grid" | "octree";

export type Raycast = { structure: Pick, };

export type RaycastWork = { rays: number, hits: number, 
/**
 * Ray–primitive tests.
 */
tests: number, 
/**
 * Slab tests of node boxes: a ray's own, and a BVH packet's interval tests (one per box
 * for the whole packet).
 */
node_boxes: number, cells: number, 
/**
 * Over the hits, the sum of 20 bits of a hash of the ray's pixel, the primitive hit and the
 * bits of its `t`: two casts with the same digest found, but for a chance of about one in
 * a million, the same primitive at the same `t`, to the last bit, for every ray. (A sum,
 * so that it adds up over bands.)
 */
hit_digest: number, };

export type RaycastStats = { structure: Structure, plan: Choice, primitives: number, 
/**
 * Building the structure, in this worker's session (kept for the next frames).
 */
build_ms: number, memory_bytes: number, work: RaycastWork, skipped: Array<Skipped>, };

export type AccelCompare = { 
/**
 * Objects in the scene (eight triangles each).
 */
objects: number, seed: number, };

export type Method = "brute-force" | "bounding-volumes" | "bvh" | "grid" | "octree";

export type MethodFigures = { method: Method, 
/**
 * Ray–primitive and bounding-volume tests per ray.
 */
tests_per_ray: number, 
/**
 * Node boxes and cells per ray.
 */
steps_per_ray: number, 
/**
 * The frame's casting time (of the rays cast) and per ray.
 */
ms: number, us_per_ray: number, 
/**
 * Building the structure (0 for the brute forces), as long as it took in this session.
 */
build_ms: number, rays_cast: number, hits: number, 
/**
 * Every hit equal to the BVH's.
 */
agree: boolean, };

export type CompareFigures = { objects: number, triangles: number, rays: number, methods: Array<MethodFigures>, 
/**
 * The tests per ray that the heat images show at full brightness.
 */
heat_max: number, ladder: Array<number>, 
/**
 * What the plan would build for this many objects.
 */
plan: Choice, };

export type GridCase = "custom" | "zero-component" | "on-boundary" | "outside" | "corner" | "corner-sectors";

export type GridTraversalRequest = { case: GridCase, 
/**
 * Cells along x, y, z.
 */
dims: [number, number, number], 
/**
 * The ray of the custom case, in grid units.
 */
origin: [number, number, number], direction: [number, number, number], };

export type GridFace = { axis: number, 
/**
 * `N_k`: `(±1, 0, 0)`, `(0, ±1, 0)` or `(0, 0, ±1)`.
 */
normal: [number, number, number], d: number, u_dot_n: number, n_dot_p: number, 
/**
 * `u·N_k > 0`: the ray can leave through it.
 */
potential: boolean, 
/**
 * `s_k = (−D_k − N_k·P_in)/(N_k·u)` for a potential face.
 */
s: number | null, };

export type TrialPlane = { 
/**
 * `m`: the axis of `u`'s largest component; the plane is its potential exit face.
 */
axis: number, 
/**
 * The two other axes `a, b`.
 */
axes: [number, number], s: number, 
/**
 * `P_in + s_m·u`, in the plane.
 */
point: [number, number, number], 
/**
 * 0–8 (see the module comment).
 */
sector: number, 
/**
 * `done` (sector 0), `side clear` (1–4) or `extra calculation` (5–8).
 */
verdict: string, 
/**
 * Sectors 5–8: the two side faces whose `s_k` decide.
 */
extra: Array<GridFace>, 
/**
 * The exit axes it finds.
 */
exit: Array<number>, };

export type GridStep = { cell: [number, number, number], t_in: number, t_out: number, p_in: [number, number, number], p_out: [number, number, number], 
/**
 * The six faces, `−x, +x, −y, +y, −z, +z`.
 */
faces: Array<GridFace>, 
/**
 * The axes of the exit face(s): the smallest `s_k` (several through an edge or corner).
 */
exit: Array<number>, 
/**
 * The ray leaves the grid here.
 */
last: boolean, 
/**
 * `tMax` and `tDelta` per axis on entering the cell (`null`: `∞`, a zero component).
 */
t_max: [number | null, number | null, number | null], t_delta: [number | null, number | null, number | null], trial: TrialPlane | null, };

export type GridTraversal = { case: GridCase, dims: [number, number, number], 
/**
 * The ray traversed (the case's, or the request's own).
 */
origin: [number, number, number], direction: [number, number, number], 
/**
 * Where the ray enters and leaves the grid (`t`), when it meets it at all.
 */
enter: number | null, leave: number | null, steps: Array<GridStep>, 
/**
 * Cells whose trial exit point fell into a corner sector (5–8).
 */
extra_calculations: number, 
/**
 * The sector numbers by position: `sectors[1 + side_b][1 + side_a]`, side −1 below the
 * face's extent, 0 within, +1 above.
 */
sectors: [[number, number, number], [number, number, number], [number, number, number]], 
/**
 * The trial plane found the smallest `s_k`'s faces in every cell.
 */
agree: boolean, };

export type OctreeViewRequest = { objects: number, seed: number, 
/**
 * Objects gathered around a few centres (where an octree adapts) or spread evenly.
 */
clustered: boolean, 
/**
 * A node holding more objects than this is divided…
 */
leaf: number, 
/**
 * …down to this depth.
 */
depth: number, 
/**
 * The ray, in the scene's units (the objects fill `[−1, 1]³`).
 */
origin: [number, number, number], direction: [number, number, number], };

export type OctNode = { min: [number, number, number], size: number, depth: number, 
/**
 * First child, or 0 for a leaf.
 */
first: number, 
/**
 * A leaf's primitives: `items[start .. start + count]`.
 */
start: number, count: number, };

export type OctreeStats = { nodes: number, leaves: number, depth: number, references: number, };

export type Octahedron = { center: [number, number, number], radius: number, };

export type LeafVisit = { 
/**
 * Index into the trace's `nodes`.
 */
node: number, t_in: number, t_out: number, 
/**
 * Objects tested here (not those tested in an earlier leaf already).
 */
tested: Array<number>, 
/**
 * The nearest hit so far changed in this leaf.
 */
found: boolean, };

export type ViewHit = { t: number, object: number, point: [number, number, number], };

export type OctreeView = { nodes: Array<OctNode>, objects: Array<Octahedron>, visits: Array<LeafVisit>, hit: ViewHit | null, stats: OctreeStats, 
/**
 * Object tests of the walk, and brute force's (every object).
 */
tests: number, brute_tests: number, origin: [number, number, number], direction: [number, number, number], };

export type SolverKind = "direct" | "jacobi" | "gauss-seidel" | "progressive" | "hierarchical" | "stochastic";

export type Nusselt = { 
/**
 * The outline on the unit hemisphere: unit vectors `(t₁, t₂, n)` components, in order.
 */
hemisphere: Array<[number, number, number]>, 
/**
 * The outline projected down onto the unit circle: `(t₁, t₂)` components.
 */
disc: Array<[number, number]>, 
/**
 * The disc's covered area over `π` (shoelace formula on the sampled outline).
 */
covered_fraction: number, 
/**
 * The exact point-to-polygon form factor (Lambert's contour integral) of the same outline.
 */
exact: number, 
/**
 * The target's front faces away from the point: it is projected all the same, but a patch
 * seen from behind receives nothing (its form factor is 0).
 */
faces_away: boolean, };

export type HemicubeStats = { hemicubes: number, 
/**
 * Targets projected onto at least one face.
 */
targets_drawn: number, 
/**
 * Skipped: every vertex at or below the source's tangent plane (cannot be seen).
 */
below_horizon: number, 
/**
 * Skipped: the hemicube's centre lies in the target's plane (seen edge-on, covers no pixel).
 */
edge_on: number, 
/**
 * Drawn but seen from behind: they hide what lies beyond them but receive nothing.
 */
back_facing: number, 
/**
 * (target, face) pairs skipped because the target lies outside one plane of the face's
 * frustum.
 */
face_culled: number, 
/**
 * Triangles cut by a face's near plane.
 */
near_clipped: number, 
/**
 * Pixel centres covered (before the depth test).
 */
fragments: number, depth_rejected: number, };

export type RadiosityProblem = { scene: RadiosityScene, 
/**
 * Cornell box: with its two blocks.
 */
blocks: boolean, 
/**
 * Cornell box: the light's emission times this.
 */
light: number, 
/**
 * Furnace: every face's reflectance and emission.
 */
rho: number, emission: number, 
/**
 * Each scene patch into `subdivide × subdivide` elements (hierarchical radiosity refines by
 * its own oracle instead).
 */
subdivide: number, solver: SolverKind, form_factors: FormFactorKind, 
/**
 * Hemicube pixels per side of the top face.
 */
resolution: number, 
/**
 * Monte Carlo samples per pair.
 */
samples: number, 
/**
 * Stochastic radiosity: rays per iteration.
 */
rays: number, 
/**
 * Hierarchical radiosity: the form-factor oracle's ε.
 */
epsilon: number, seed: number, 
/**
 * Stop after this many bounces (Jacobi, hierarchical, stochastic).
 */
bounces: number | null, tolerance: number, };

export type RadiosityScene = "cornell" | "furnace";

export type FormFactorKind = "analytic" | "hemicube" | "montecarlo";

export type Orbit = { yaw: number, pitch: number, zoom: number, };

export type Interpolation = "gouraud" | "flat";

export type Shown = "radiosity" | "unshot" | "reflectance";

export type RadiosityView = { solve: RadiosityProblem, view: Orbit, show: Shown, interpolation: Interpolation, 
/**
 * Draw the element mesh.
 */
mesh: boolean, 
/**
 * Display value `(exposure · B)^(1/2.2)`.
 */
exposure: number, 
/**
 * The state after this step of the solver's trace (`radiosity-steps`), instead of the
 * solution.
 */
step: number | null, 
/**
 * With a shooting step: show `B + ρ·ambient`, the unshot light as an ambient term.
 */
ambient: boolean, 
/**
 * Outline this element (a shooting step outlines its shooter when none is given).
 */
highlight: number | null, };

export type RadiositySceneStats = { elements: number, triangles: number, show: Shown, 
/**
 * The solve behind the picture (none for a step or the reflectances).
 */
summary: SolveSummary | null, 
/**
 * The step shown.
 */
step: StepRecord | null, highlight: number | null, 
/**
 * The largest radiosity shown, per channel.
 */
max: [number, number, number], work: RasterStats, };

export type SolveRequest = { solve: RadiosityProblem, 
/**
 * Work per request, in milliseconds.
 */
budget_ms: number, };

export type SolveProgress = { 
/**
 * `form factors`, `shooting`, `solving` or `done`.
 */
phase: string, done: number, total: number, finished: boolean, 
/**
 * Once finished: what the solve did.
 */
summary: SolveSummary | null, };

export type SolveSummary = { solver: string, elements: number, iterations: number, residual: number, converged: boolean, message: string | null, form_factor_seconds: number, 
/**
 * The matrix was computed for another solver of the same geometry and reused.
 */
form_factors_reused: boolean, solve_seconds: number, 
/**
 * How the form factors were computed, and why none were where none were.
 */
form_factors: string | null, form_factors_skipped: string | null, 
/**
 * Hemicube rows computed (progressive refinement with rows on demand).
 */
rows_used: number, 
/**
 * Hierarchical radiosity: links between the quadtrees' nodes.
 */
links: number | null, };

export type StepRecord = { 
/**
 * 0 is the start (`B = E`).
 */
k: number, 
/**
 * Sweeps, shots or bounces done.
 */
iterations: number, 
/**
 * From the scene: the matrix (for solvers that need it) and the steps so far.
 */
seconds: number, 
/**
 * `‖B − B_direct‖₂ / ‖B_direct‖₂` over the elements and channels (`B_direct` with analytic
 * form factors).
 */
error: number, 
/**
 * The step's update relative to `‖E‖∞` (the largest unshot `ΔB` for shooting).
 */
update: number, shooter: number | null, shooter_surface: string | null, 
/**
 * The shooter's unshot power `A_i ΔB_i` (summed over the channels) and the `ΔB_i` it shot.
 */
power: number | null, delta_b: [number, number, number] | null, 
/**
 * `Σ_j A_j ΔB_j` left after the step.
 */
unshot_power: number | null, };

export type StepsTrace = { solver: string, elements: number, 
/**
 * The recorded steps, step 0 first.
 */
steps: Array<StepRecord>, 
/**
 * Every iteration's error against time (log-spaced when there are many).
 */
curve: Array<ConvergencePoint>, iterations: number, converged: boolean, 
/**
 * Steps run beyond the recorded ones.
 */
unrecorded: number, matrix_seconds: number, direct_seconds: number, 
/**
 * Where this solver's clock starts: the matrix's time, or 0 for solvers without one.
 */
offset_seconds: number, 
/**
 * How the step times were measured.
 */
timing: string, };

export type ConvergencePoint = { iterations: number, seconds: number, error: number, };

export type HemicubeRequest = { 
/**
 * The scene and its subdivision (the other fields do not matter here).
 */
solve: RadiosityProblem, 
/**
 * The element whose hemicube is shown.
 */
patch: number, 
/**
 * Pixels per side of the top face (even).
 */
resolution: number, };

export type HemicubeStatsView = { patch: number, surface: string, elements: number, resolution: number, area: number, centroid: [number, number, number], normal: [number, number, number], 
/**
 * `Σ_j F_ij`: 1 in a closed scene, less where the hemicube sees out of the open box.
 */
row_sum: number, 
/**
 * `F_ij` summed over each surface's elements.
 */
per_surface: Array<FormFactorShare>, 
/**
 * The largest `F_ij`.
 */
top: Array<FormFactorShare>, back_facing: number, 
/**
 * Each surface's colour in the item buffer (display values in [0, 1]).
 */
palette: Array<[number, number, number]>, work: HemicubeStats, };

export type FormFactorShare = { element: number, surface: string, form_factor: number, };

export type MatrixRequest = { solve: RadiosityProblem, 
/**
 * 0 red, 1 green, 2 blue.
 */
channel: number, row: number, column: number, };

export type MatrixStats = { n: number, channel: number, 
/**
 * The surface of each patch (row).
 */
names: Array<string>, areas: Array<number>, rho: Array<number>, e: Array<number>, 
/**
 * The solution `B` of this channel (Gaussian elimination).
 */
b: Array<number>, 
/**
 * `I − ρF`, row-major.
 */
matrix: Array<number>, 
/**
 * `Σ_j F_ij` per row.
 */
row_sums: Array<number>, row: number, column: number, 
/**
 * For the selected row `i`: `Σ_j F_ij B_j` (what patch `i` gathers) and `((I − ρF) B)_i`,
 * which is `E_i` up to rounding.
 */
gathered: number, lhs: number, 
/**
 * `F_ij` and `F_ji` of the selected cell, and `A_i F_ij − A_j F_ji` (reciprocity).
 */
f_ij: number, f_ji: number, reciprocity: number, };

export type FormFactorRequest = { 
/**
 * The source patch `i`: a `width × height` rectangle in the plane z = 0, centred at the
 * origin, facing up.
 */
source_width: number, source_height: number, target: PlacedPatch, resolution: number, hemicubes: number, samples: number, seed: number, 
/**
 * Samples per edge of the projected outlines.
 */
per_edge: number, 
/**
 * The picture: its camera orbit and size in pixels.
 */
view: Orbit, width: number, height: number, };

export type PlacedPatch = { centre: [number, number, number], tilt: number, turn: number, width: number, height: number, };

export type FormFactorAnswer = { 
/**
 * The patches as `illum formfactor --from` and `--to` read them.
 */
from: string, to: string, analytic: MethodResult, hemicube: MethodResult, montecarlo: MethodResult, 
/**
 * The slides' `cos φ_i cos φ_j A_j / (π r²)` at the centroids.
 */
small_patch: MethodResult, 
/**
 * `F_ji = F_ij A_i / A_j` (reciprocity).
 */
reciprocal: number, geometry: PairGeometry, 
/**
 * Seen from the source's centre.
 */
nusselt: Nusselt, lines: Array<Polyline>, };

export type MethodResult = { form_factor: number, 
/**
 * Mean seconds of one evaluation (repeated until a few milliseconds have passed).
 */
seconds: number, 
/**
 * `|F − F_analytic|`.
 */
error: number, 
/**
 * Monte Carlo: the estimate's standard error.
 */
standard_error: number | null, };

export type PairGeometry = { r: number, phi_i_deg: number, phi_j_deg: number, area_i: number, area_j: number, };

export type Polyline = { 
/**
 * `source`, `target`, `hemisphere`, `on-hemisphere`, `on-disc`, `ray`, `drop`, `normal`,
 * `centres`.
 */
kind: string, points: Array<[number, number]>, closed: boolean, };

export type PickRequest = { solve: RadiosityProblem, view: Orbit, width: number, height: number, x: number, y: number, };

export type PickAnswer = { element: number | null, surface: string | null, elements: number, };

export type LinksRequest = { solve: RadiosityProblem, view: Orbit, width: number, height: number, receiver: string, max_links: number, };

export type LinksAnswer = { lines: Array<LinkLine>, 
/**
 * Links of the receiver, and of the whole hierarchy.
 */
receiver_links: number, links: number, leaves: number, 
/**
 * The `leaves²` interactions a uniform mesh of the same leaves would need.
 */
uniform_interactions: number, 
/**
 * The scene's surfaces (the receivers to choose from).
 */
surfaces: Array<string>, };

export type LinkLine = { from: [number, number], to: [number, number], 
/**
 * The deeper of the two nodes' levels (0: a whole scene patch).
 */
level: number, form_factor: number, };

export type TeapotTerms = { scene: PolygonScene, ambient: boolean, diffuse: boolean, specular: boolean, tone: Tone, };

export type ToneWork = { clipped_pixels: number, triangles: number, 
/**
 * Zero-area triangles (in view space), skipped.
 */
degenerate: number, back_facing_culled: number, 
/**
 * Triangles entirely behind the near plane, skipped.
 */
behind_near: number, 
/**
 * Triangles cut by the near plane.
 */
near_clipped: number, 
/**
 * Pixel centres covered (before the depth test).
 */
fragments: number, depth_rejected: number, 
/**
 * Evaluations of the illumination model per polygon (flat), vertex (Gouraud) and pixel
 * (Phong, exact).
 */
polygon_shadings: number, vertex_shadings: number, pixel_shadings: number, };

export type TermsStats = { shading: Shading, triangles: number, lights: number, ambient: boolean, diffuse: boolean, specular: boolean, tone: Tone, work: ToneWork, skipped: Array<Skipped>, };

export type BuildUp = { scene: PolygonScene, tone: Tone, };

export type BuildUpWork = { clipped_ambient: number, clipped_diffuse: number, clipped_full: number, triangles: number, 
/**
 * Zero-area triangles (in view space), skipped.
 */
degenerate: number, back_facing_culled: number, 
/**
 * Triangles entirely behind the near plane, skipped.
 */
behind_near: number, 
/**
 * Triangles cut by the near plane.
 */
near_clipped: number, 
/**
 * Pixel centres covered (before the depth test).
 */
fragments: number, depth_rejected: number, 
/**
 * Evaluations of the illumination model per polygon (flat), vertex (Gouraud) and pixel
 * (Phong, exact).
 */
polygon_shadings: number, vertex_shadings: number, pixel_shadings: number, };

export type BuildUpStats = { shading: Shading, triangles: number, lights: number, tone: Tone, work: BuildUpWork, 
/**
 * What the whole model's plan left out.
 */
skipped: Array<Skipped>, };

export type AmbientScene = { ia: number, teapot_ka: number, cone_ka: number, shading: Shading, tone: Tone, };

export type AmbientObject = { name: string, ka: number, ambient: number, };

export type AmbientStats = { objects: Array<AmbientObject>, triangles: number, tone: Tone, work: ToneWork, skipped: Array<Skipped>, };

export type IncidenceScene = { theta_deg: number, kd: number, il: number, };

export type IncidenceStats = { theta_deg: number, cos_theta: number, 
/**
 * `max(0, N·L)`.
 */
n_dot_l: number, 
/**
 * `I = k_d·I_l·max(0, cos θ)`.
 */
intensity: number, 
/**
 * The lit strip's width in beam widths, `1/cos θ` (none when the light comes from behind).
 */
footprint: number | null, 
/**
 * Labels of the diagram, then of the patch.
 */
labels: Array<Label>, patch_labels: Array<Label>, };

export type AngleRequest = { width: number, height: number, x: number, y: number, };

export type AngleAnswer = { theta_deg: number, };

export type LambertCurveRequest = { kd: number, il: number, theta_deg: number, step_deg: number, };

export type CurvePoint = { x: number, y: number, };

export type LambertCurve = { theta_deg: Array<number>, cos: Array<number>, intensity: Array<number>, at: CurvePoint, };

export type CosPower = { ns: Array<number>, step_deg: number, };

export type CosPowerCurve = { ns: number, values: Array<number>, 
/**
 * The half-width: the angle where the lobe falls to 1/2, `acos(2^(−1/n))` (90° for n = 0,
 * where the lobe is 1 everywhere).
 */
half_width_deg: number, };

export type CosPowerCurves = { phi_deg: Array<number>, curves: Array<CosPowerCurve>, };

export type FresnelCurves = { media: Array<Medium>, inside: boolean, step_deg: number, };

export type FresnelCurve = { name: string, metal: boolean, 
/**
 * Whether the light arrives from inside (dielectrics only; metals are always seen from air).
 */
inside: boolean, exact: Array<number>, schlick: Array<number>, exact_rgb: Array<[number, number, number]>, 
/**
 * Dielectrics: the Brewster angle `atan(n₂/n₁)`, where the p-polarized reflection vanishes.
 */
brewster_deg: number | null, 
/**
 * From inside: the critical angle `asin(n₂/n₁)`, past which the reflection is total.
 */
critical_deg: number | null, };

export type FresnelCurveSet = { theta_deg: Array<number>, media: Array<FresnelCurve>, };

export type SphereLighting = { ia: number, il: number, direction: [number, number, number], };

export type SpheresStats = { spheres: Array<BallStats>, 
/**
 * Clipped pixels over all images.
 */
clipped_pixels: number, tone: Tone, 
/**
 * Rows and columns of a table (a row: 1 × the number of spheres).
 */
rows: number, columns: number, };

export type DiffuseRow = { kd: Array<number>, ka: number, lighting: SphereLighting, tone: Tone, };

export type Highlight = { dull_ns: number, shiny_ns: number, ka: number, kd: number, ks: number, specular_term: boolean, model: Specular, lighting: SphereLighting, tone: Tone, };

export type SpecularTable = { ks: Array<number>, ns: Array<number>, ka: number, kd: number, model: Specular, lighting: SphereLighting, tone: Tone, };

export type FresnelSphere = { medium: Medium, ns: number, ka: number, kd: number, lighting: SphereLighting, tone: Tone, };

export type BlinnExponent = "fitted" | "classic" | "same" | "custom";

export type PhongBlinn = { ns: number, blinn: BlinnExponent, blinn_ns: number, ka: number, kd: number, ks: number, lighting: SphereLighting, gain: number, tone: Tone, };

export type PhongBlinnStats = { phong_ns: number, blinn_ns: number, blinn: BlinnExponent, fit: Fit, 
/**
 * Phong's sphere, then Blinn's.
 */
spheres: Array<BallStats>, 
/**
 * Blinn's image against Phong's, over the sphere: RMSE and largest difference (of any
 * channel).
 */
rmse: number, max_difference: number, tone: Tone, };

export type SpecularVectors = { scene: PhongBlinn, side: number, x: number, y: number, };

export type VectorStats = { 
/**
 * Whether the pixel shows the sphere (otherwise only `labels` and the exponents are set).
 */
hit: boolean, point: [number, number, number] | null, n: [number, number, number] | null, l: [number, number, number] | null, v: [number, number, number] | null, r: [number, number, number] | null, 
/**
 * `None` where `L = −V`.
 */
h: [number, number, number] | null, n_dot_l: number | null, v_dot_r: number | null, n_dot_h: number | null, 
/**
 * φ, the angle between V and R, and the angle between N and H, in degrees.
 */
phi_deg: number | null, half_deg: number | null, 
/**
 * The terms at the point: `k_a·I_a`, `k_d·I_l·(N·L)`, Phong's `k_s·I_l·(V·R)^n` and Blinn's
 * `k_s·I_l·(N·H)^n'`.
 */
ambient: number | null, diffuse: number | null, phong: number | null, blinn: number | null, phong_ns: number, blinn_ns: number, labels: Array<Label>, };

export type Aim = "brightest" | "highlight";

export type SphereLight = { width: number, height: number, x: number, y: number, aim: Aim, };

export type BlinnFitRequest = { ns: number, light: [number, number, number], grid: number, };

export type MappingObject = "teapot" | "sphere" | "cylinder" | "cube" | "plane" | "cut_cube" | "cut_sphere";

export type MappingOrbit = { azimuth_deg: number, elevation_deg: number, 
/**
 * Distance over the object's framing distance.
 */
zoom: number, fov_deg: number, };

export type LightAngles = { azimuth_deg: number, elevation_deg: number, };

export type ImageSource = { "type": "checker", size: number, check: number, } | { "type": "bricks", size: number, } | { "type": "text", size: number, line_height: number, seed: number, } | { "type": "grid", size: number, cells: number, line: number, } | { "type": "dimples", size: number, cells: number, radius: number, seed: number, } | { "type": "coin", size: number, } | { "type": "spots", size: number, count: number, seed: number, } | { "type": "noise", size: number, scale: number, octaves: number, seed: number, } | { "type": "slice", solid: SolidSpec, size: number, } | { "type": "upload", data: string, };

export type TextureSpec = { image: ImageSource, filter: FilterMethod, wrap: Wrap, m_t: TextureSurface, 
/**
 * The colours a procedural image's grey levels 0 and 1 become.
 */
colours: [Rgb, Rgb] | null, };

export type SolidSpec = { pattern: Solid, seed: number, scale: number, tint: Rgb, };

export type BumpSpec = { image: ImageSource, scale: number, wrap: Wrap, m_t: TextureSurface, repairs: BumpRepairs, };

export type BumpRepairs = { parallax: boolean, face_viewer: boolean, bump_shadows: boolean, back_side: boolean, shadow_method: ShadowMethod, horizon_directions: number, 
/**
 * With `parallax`: march the view ray through the height field (steep parallax / relief
 * mapping) instead of the one-lookup offset, so that bumps hide each other.
 */
relief: boolean, };

export type ShadowMethod = "march" | "horizon_map";

export type EnvironmentSource = { "type": "sky" } & Sky | { "type": "room" } & Room | { "type": "upload", data: string, };

export type MapKind = "cube" | "sphere" | "latlong";

export type EnvironmentSpec = { source: EnvironmentSource, map: MapKind, 
/**
 * Face side of the cube map, height of a sphere or latitude-longitude map.
 */
size: number, blur: number, prefilter: number | null, area: boolean, };

export type Layer = { "type": "dirt", image: ImageSource, amount: number, m_t: TextureSurface, } | { "type": "light_map", image: ImageSource, strength: number, m_t: TextureSurface, } | { "type": "annotation", image: ImageSource, ink: Rgb, m_t: TextureSurface, };

export type DisplacementSpec = { image: ImageSource, scale: number, wrap: Wrap, m_t: TextureSurface, };

export type SceneMaterial = { texture: TextureSpec | null, solid: SolidSpec | null, bump: BumpSpec | null, environment: EnvironmentSpec | null, layers: Array<Layer>, displacement: DisplacementSpec | null, ka: Rgb, kd: Rgb, ks: Rgb, ns: number, kr: Rgb, kt: Rgb, eta: number, 
/**
 * A medium whose Fresnel reflectance `W(θ)` replaces `k_s` (slide "Fresnel Specular
 * Reflection Coefficient"); `none` keeps the constant `k_s`.
 */
fresnel: Medium, 
/**
 * A solid checkerboard of two diffuse colours (`kd` and the checker's), for the ray
 * tracer's checkered floor; `null` for none. The polygon renderer draws `kd` throughout.
 */
checker: Checker | null, };

export type TextureSurface = { a_u: number, b_u: number, c_u: number, a_v: number, b_v: number, c_v: number, };

export type Wrap = "repeat" | "clamp";

export type Solid = { "type": "wood" } & Wood | { "type": "marble" } & Marble | { "type": "foam" } & Foam;

export type Wood = { 
/**
 * Rings per unit of radius, in (0, 1000].
 */
ring_frequency: number, 
/**
 * How far noise shifts the rings, in ring widths, [0, 10].
 */
turbulence: number, 
/**
 * Spatial frequency of the disturbing noise, (0, 1000].
 */
noise_scale: number, 
/**
 * Octaves of the disturbing noise, 0 ..= 8.
 */
octaves: number, 
/**
 * Exponent shaping a ring's light-to-dark profile, [0.1, 10].
 */
sharpness: number, light: number, dark: number, };

export type Marble = { 
/**
 * Veins per unit along x (times 2π), (0, 1000].
 */
frequency: number, 
/**
 * Strength of the turbulence, [0, 100].
 */
amount: number, 
/**
 * Spatial frequency of the turbulence, (0, 1000].
 */
noise_scale: number, 
/**
 * Octaves of the turbulence, 1 ..= 8.
 */
octaves: number, light: number, dark: number, };

export type Foam = { 
/**
 * Bubbles per unit, (0, 1000].
 */
scale: number, 
/**
 * Wall thickness in cell units, (0, 1].
 */
wall: number, light: number, dark: number, };

export type Sky = { zenith: [number, number, number], horizon: [number, number, number], ground: [number, number, number], 
/**
 * Direction towards the sun (any non-zero length).
 */
sun_direction: [number, number, number], sun: [number, number, number], 
/**
 * The sun lobe's angular width (standard deviation) in degrees, [0.5, 45].
 */
sun_width_deg: number, };

export type Room = { walls: [[number, number, number], [number, number, number], [number, number, number], [number, number, number]], floor: [[number, number, number], [number, number, number]], ceiling: [number, number, number], window: [number, number, number], 
/**
 * Floor checks per unit (the room spans [−1, 1]³).
 */
checks: number, };

export type FilterMethod = "nearest" | "bilinear" | "mipmap" | "sat" | "reference";

export type Differences = { 
/**
 * `b` at `u ± Δu` (or `u` itself where a one-sided difference is taken at a clamped edge).
 */
b_u_plus: number, b_u_minus: number, b_v_plus: number, b_v_minus: number, 
/**
 * The parameter distance between the two samples of each difference.
 */
span_u: number, span_v: number, b_u: number, b_v: number, };

export type Scheme = "forward" | "central";

export type BumpStep = { "kind": "surface", p_u: [number, number, number], p_v: [number, number, number], big_n: [number, number, number], n: [number, number, number], } | { "kind": "differences" } & Differences | { "kind": "terms", b_v_pu_x_n: [number, number, number], b_u_n_x_pv: [number, number, number], } | { "kind": "result", n_prime: [number, number, number], n_prime_unit: [number, number, number], };

export type WaveField = { amplitude: number, cycles: number, };

export type TextureInterpolation = "perspective" | "affine";

export type DetailWork = { texture_samples: number, texel_reads: number, table_reads: number, 
/**
 * Bilinear reads per mip level (a level never read was never needed).
 */
mip_level_reads: [number, number, number, number, number, number, number, number, number, number, number, number, number, number, number, number], anisotropic_probes: number, 
/**
 * Second mip levels left out (magnification, coarsest level, exact match).
 */
second_levels_skipped: number, solid_evaluations: number, layer_lookups: number, bump_lookups: number, 
/**
 * Tangent frames `(P_u, P_v)` from the surface's closed form, and from the mesh's
 * surface parameters (per triangle).
 */
tangents_analytic: number, tangents_from_uv: number, 
/**
 * Fragments whose bump normal was computed without a tangent frame (none could be had):
 * the interpolated normal is used.
 */
tangents_missing: number, parallax_lookups: number, 
/**
 * Fragments whose lookup came from the relief march ([`RELIEF_STEPS`] height reads each).
 */
relief_marches: number, shadow_marches: number, 
/**
 * Bump shadows read from the horizon map (8 texel reads each) instead of marched.
 */
horizon_lookups: number, environment_lookups: number, 
/**
 * Background pixels that show the environment along their view ray.
 */
background_lookups: number, };

export type MappingScene = { object: MappingObject, 
/**
 * Absent: the object's own ([`MappingObject::default_tessellation`]).
 */
tessellation: number | null, orbit: MappingOrbit, 
/**
 * Where the one directional light is.
 */
light: LightAngles, light_intensity: number, 
/**
 * The ambient intensity `I_a`.
 */
ambient: number, material: SceneMaterial, 
/**
 * Show the material's environment where no object is (the enclosing universe).
 */
background: boolean, interpolation: TextureInterpolation, cull_back_faces: boolean, };

export type TexturedWork = { triangles: number, 
/**
 * Zero-area triangles (in view space), skipped.
 */
degenerate: number, back_facing_culled: number, 
/**
 * Triangles entirely behind the near plane, skipped.
 */
behind_near: number, 
/**
 * Triangles cut by the near plane.
 */
near_clipped: number, 
/**
 * Pixel centres covered (before the depth test).
 */
fragments: number, depth_rejected: number, 
/**
 * Evaluations of the illumination model per polygon (flat), vertex (Gouraud) and pixel
 * (Phong, exact).
 */
polygon_shadings: number, vertex_shadings: number, pixel_shadings: number, texture_samples: number, texel_reads: number, table_reads: number, 
/**
 * Bilinear reads per mip level (a level never read was never needed).
 */
mip_level_reads: [number, number, number, number, number, number, number, number, number, number, number, number, number, number, number, number], anisotropic_probes: number, 
/**
 * Second mip levels left out (magnification, coarsest level, exact match).
 */
second_levels_skipped: number, solid_evaluations: number, layer_lookups: number, bump_lookups: number, 
/**
 * Tangent frames `(P_u, P_v)` from the surface's closed form, and from the mesh's
 * surface parameters (per triangle).
 */
tangents_analytic: number, tangents_from_uv: number, 
/**
 * Fragments whose bump normal was computed without a tangent frame (none could be had):
 * the interpolated normal is used.
 */
tangents_missing: number, parallax_lookups: number, 
/**
 * Fragments whose lookup came from the relief march ([`RELIEF_STEPS`] height reads each).
 */
relief_marches: number, shadow_marches: number, 
/**
 * Bump shadows read from the horizon map (8 texel reads each) instead of marched.
 */
horizon_lookups: number, environment_lookups: number, 
/**
 * Background pixels that show the environment along their view ray.
 */
background_lookups: number, };

export type MappingStats = { triangles: number, work: TexturedWork, skipped: Array<Skipped>, };

export type BumpProbe = { scene: BumpSphere, width: number, height: number, x: number, y: number, };

export type BumpAnswer = { hit: boolean, point: [number, number, number] | null, 
/**
 * Texture space `(s, t)` the bump map was read at, and the surface's `(u, v)`.
 */
st: [number, number] | null, uv: [number, number] | null, 
/**
 * The slide's steps: P_u, P_v, N, n; the map's finite differences (in texture space);
 * the two terms; N' and its unit vector. `b_u`, `b_v` in the terms are per unit of the
 * surface's (u, v), through `M_T⁻¹` (the chain rule).
 */
steps: Array<BumpStep>, b_u: number | null, b_v: number | null, 
/**
 * The angle between n and N' in degrees.
 */
tilt_deg: number | null, };

export type BumpSphere = MappingScene;

export type DisplacementCompare = { slices: number, light: LightAngles, };

export type DisplacementStats = { bump: SideStats, displaced: SideStats, 
/**
 * Pixels covered by one of the two outlines only.
 */
outline_pixels: number, 
/**
 * RMSE of the displaced mesh's outline against the exact displaced outline (720
 * directions), and of the bump-mapped sphere's (its circle: `A/√2`).
 */
outline_rmse: number, bump_outline_rmse: number, };

export type SideStats = { triangles: number, vertices: number, ms: number, work: TexturedWork, };

export type BumpRepresentation = { field: WaveField, 
/**
 * Texels per side `N`; the step of the differences is one texel, `Δu = 1/N`.
 */
texels: number, scheme: Scheme, };

export type RepresentationProbe = { scene: BumpRepresentation, width: number, height: number, x: number, y: number, };

export type RepresentationAnswer = { inside: boolean, texel: [number, number] | null, uv: [number, number] | null, b: number | null, differences: Differences | null, 
/**
 * The exact `(∂b/∂u, ∂b/∂v)` at the texel's centre.
 */
exact: [number, number] | null, normal: [number, number, number] | null, exact_normal: [number, number, number] | null, normal_error_deg: number | null, };

export type RepresentationStats = { texels: number, 
/**
 * `Δu = 1/N`.
 */
step: number, 
/**
 * RMSE and largest error of `b_u` and `b_v` together, over every texel centre.
 */
rms_error: number, max_error: number, 
/**
 * The largest exact slope, `2πk·A` (what the error compares with).
 */
max_slope: number, 
/**
 * The largest angle between the normal from the differences and the exact one, degrees.
 */
max_normal_error_deg: number, };

export type BumpMapStats = { width: number, height: number, 
/**
 * `[min, max]` of `b` (surface units) and of `b_u`, `b_v` (per unit of texture space).
 */
b: [number, number], b_u: [number, number], b_v: [number, number], };

export type BumpMaps = { bump: BumpSpec, };

export type ChainAnswer = { texture: [number, number] | null, surface: [number, number] | null, screen: [number, number] | null, point: [number, number, number] | null, 
/**
 * Fractions of the texture, surface and screen pictures.
 */
marks: [[number, number] | null, [number, number] | null, [number, number] | null], 
/**
 * The screen pixel's corners carried back to texture space (its footprint).
 */
footprint: [[number, number], [number, number], [number, number], [number, number]] | null, steps: Array<MappingStep>, };

export type ChainProbe = { chain: TextureChain, width: number, height: number, space: Space, point: [number, number], };

export type ChainStats = { m_t: TextureSurface, m_t_inverse: TextureSurface, determinant: number, 
/**
 * The surface's parameter domain `[0, u₁] × [0, v₁]`.
 */
domain: [number, number], inverse: InverseStats, };

export type CylinderAnswer = { hit: boolean, radius: number, height: number, point: [number, number, number] | null, 
/**
 * `u = atan2(y, x)`, accurate to a rounding everywhere, and the slide's `cos⁻¹(x/r)`.
 */
u: number | null, u_acos: number | null, v: number | null, s: number | null, t: number | null, 
/**
 * Back again: `M_T` and the surface point from `(s, t)`, and how far it lands from the
 * point (the round trip's error).
 */
round_trip: number | null, steps: Array<MappingStep>, };

export type CylinderProbe = { cylinder: TextureCylinder, width: number, height: number, x: number, y: number, };

export type Envmap = MappingScene;

export type EnvmapAnswer = { hit: boolean, point: [number, number, number] | null, 
/**
 * The (bump-mapped) unit normal, the unit direction towards the eye, and `R`.
 */
normal: [number, number, number] | null, view: [number, number, number] | null, reflect: [number, number, number] | null, n_dot_v: number | null, 
/**
 * Where `R` falls in the map's picture, and the pixel's area reflected onto it (the
 * corners of `R ± ΔR_x/2 ± ΔR_y/2`).
 */
map: [number, number] | null, area: [[number, number], [number, number], [number, number], [number, number]] | null, 
/**
 * Where the view ray itself falls on the map when the pixel shows the background.
 */
background: [number, number] | null, };

export type EnvmapImage = { environment: EnvironmentSpec, };

export type EnvmapProbe = { scene: Envmap, width: number, height: number, x: number, y: number, map_width: number, map_height: number, };

export type FilterCompareStats = { 
/**
 * Whether the exact reference (first picture) and the differences are in the images:
 * then they are `[exact, m₀, m₀ − exact, m₁, …]`, else the filtered `[m₀, m₁, …]` alone.
 */
exact: boolean, 
/**
 * The time the reference took when it was made (it is kept per view).
 */
reference_ms: number | null, covered_pixels: number, methods: Array<FilterMethodStats>, 
/**
 * The minification at the picture's centre: `ρ = max(|dx|, |dy|)` of its footprint in
 * texels per pixel (the knob of the filters' error curves).
 */
centre_minification: number | null, };

export type FilterMethodStats = { method: FilterMethod, 
/**
 * Against the exact area average, over the covered pixels (none without the reference).
 */
rmse: number | null, ms: number, work: DetailWork, 
/**
 * Mip levels (of those built) this frame never read.
 */
levels_never_sampled: number | null, };

export type FilterStats = { 
/**
 * Lookups made.
 */
samples: number, 
/**
 * Texels read (of the texture, or of a pyramid level).
 */
texel_reads: number, 
/**
 * Summed-area table entries read.
 */
table_reads: number, 
/**
 * Bilinear reads per mip level.
 */
level_reads: [number, number, number, number, number, number, number, number, number, number, number, number, number, number, number, number], 
/**
 * Probes of anisotropic mip lookups.
 */
anisotropic_probes: number, 
/**
 * Boxes the summed-area table widened to its minimum extent.
 */
widened_boxes: number, 
/**
 * Work left out, with the reason.
 */
skipped: Skips, };

export type FilterStep = { "kind": "footprint", center: [number, number], dx: [number, number], dy: [number, number], size: number, bounding_box: [[number, number], [number, number]], } | { "kind": "nearest", texel: [number, number], value: number, } | { "kind": "bilinear", level: number, x: number, y: number, texels: [[number, number], [number, number], [number, number], [number, number]], values: [number, number, number, number], weights: [number, number, number, number], value: number, } | { "kind": "level", rho: number, lambda: number, level: number, fraction: number, second_level_skipped: string | null, } | { "kind": "blend", values: [number, number], fraction: number, value: number, } | { "kind": "sat_box", corners: [[number, number], [number, number], [number, number], [number, number]], sums: [number, number, number, number], area: number, value: number, } | { "kind": "reference", lo: [number, number], hi: [number, number], texels: number, area: number, value: number, } | { "kind": "reference_parallelogram", corners: [[number, number], [number, number], [number, number], [number, number]], cells_clipped: number, cells_whole: number, area: number, value: number, };

export type FilterTrace = { method: FilterMethod, steps: Array<FilterStep>, value: number, };

export type FootprintAnswer = { hit: boolean, st: [number, number] | null, center: [number, number] | null, dx: [number, number] | null, dy: [number, number] | null, 
/**
 * `ρ = max(|dx|, |dy|)` and the footprint's area, in texels.
 */
size: number | null, area: number | null, traces: Array<FilterTrace>, };

export type FootprintProbe = { filter: TextureFilter, width: number, height: number, x: number, y: number, };

export type ForwardStats = { texels: number, 
/**
 * Texels written to a pixel (the nearest of those landing there wins).
 */
splatted: number, 
/**
 * Texels `M_T` carries off the surface's parameter domain.
 */
off_surface: number, behind_eye: number, off_screen: number, 
/**
 * Texels landing behind an already written, nearer texel.
 */
depth_rejected: number, 
/**
 * Texels that landed on a pixel already written (wasted under minification).
 */
overdraw: number, pixels_hit: number, 
/**
 * Pixels the surface covers (by their centre's ray, as inverse scanning sees them).
 */
pixels_covered: number, 
/**
 * Covered pixels no texel landed in.
 */
holes: number, };

export type HorizonAnswer = { 
/**
 * Whether the pixel shows the bump-mapped surface (else nothing was compared).
 */
hit: boolean, directions: number, 
/**
 * The light in height-field coordinates `(Δs, Δt, Δheight)`, and its elevation and
 * azimuth there (where the horizon angles are measured: height against texture
 * coordinates, not the scene's angles).
 */
light_st: [number, number, number] | null, elevation_deg: number | null, azimuth_deg: number | null, comparison: ShadowComparison | null, 
/**
 * Building the horizon map (once per height field and k), shading every comparison point
 * from it, and marching every point.
 */
build_ms: number, horizon_ms: number, march_ms: number, 
/**
 * Why nothing was compared, when nothing was.
 */
message: string | null, };

export type ImageCheck = { image: ImageSource, };

export type ImageInfo = { width: number, height: number, };

export type InverseStats = { pixels: number, 
/**
 * Rays cast: one per pixel centre, plus the neighbours' rays for the footprints.
 */
rays: number, covered: number, filter: FilterStats, };

export type Look = { eye: [number, number, number], look_at: [number, number, number], up: [number, number, number], fov_deg: number, };

export type MappedSurface = { "type": "plane", origin: [number, number, number], edge_u: [number, number, number], edge_v: [number, number, number], } | { "type": "quarter_cylinder", radius: number, height: number, };

export type MappingStep = { "kind": "pixel", x: number, y: number, depth: number | null, } | { "kind": "ray", origin: [number, number, number], direction: [number, number, number], } | { "kind": "surface_point", point: [number, number, number], lambda: number, } | { "kind": "miss", reason: string, } | { "kind": "surface_params", u: number, v: number, u_acos: number | null, } | { "kind": "texture_coords", s: number, t: number, inside: boolean, };

export type ProceduralSlice = { solid: SolidSpec, z: number, extent: number, };

export type ScanStats = { forward: ForwardStats, forward_ms: number, inverse: InverseStats, inverse_ms: number, };

export type ShadowComparison = { points: number, 
/**
 * Points where one says lit (factor ≥ ½) and the other shadowed.
 */
disagree: number, 
/**
 * RMSE of the horizon map's factor against the march's 0/1.
 */
rmse: number, 
/**
 * Points the march finds lit.
 */
lit: number, };

export type SkippedWork = { work: string, reason: string, count: number, };

export type Skips = Array<SkippedWork>;

export type SolidScene = MappingScene;

export type Space = "texture" | "surface" | "screen";

export type SurfaceDetail = { checks: number, tilt_deg: number, light: LightAngles, };

export type SurfaceStats = { facets: SideStats, texture: SideStats, };

export type TextureChain = { surface: MappedSurface, m_t: TextureSurface, look: Look, image: ImageSource, filter: FilterMethod, };

export type TextureCylinder = { radius: number, height: number, look: Look, image: ImageSource, filter: FilterMethod, };

export type TextureFilter = { tilt_deg: number, size: number, check: number, repeat: number, methods: Array<FilterMethod>, 
/**
 * A difference of `1/gain` shows at full colour.
 */
gain: number, 
/**
 * Whether to draw the exact reference and the differences from it. Off, a frame while a
 * control is dragged: the filtered pictures alone, unless the reference of this view is
 * already kept (then everything, as with it on).
 */
exact: boolean, };

export type TextureSamples = MappingScene;

export type TextureScan = { texels: number, check: number, surface: MappedSurface, m_t: TextureSurface, look: Look, 
/**
 * The filter inverse scanning averages the footprint with.
 */
filter: FilterMethod, };
