// Generated from the Rust types of the core by `cargo test -p illum --test generated`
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
fresnel: Medium, };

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

export type MappingObject = "teapot" | "sphere" | "cylinder" | "cube" | "plane" | "cut_cube" | "cut_sphere";

export type Orbit = { azimuth_deg: number, elevation_deg: number, 
/**
 * Distance over the object's framing distance.
 */
zoom: number, fov_deg: number, };

export type LightAngles = { azimuth_deg: number, elevation_deg: number, };

export type ImageSource = { "type": "checker", size: number, check: number, } | { "type": "bricks", size: number, } | { "type": "text", size: number, line_height: number, seed: number, } | { "type": "grid", size: number, cells: number, line: number, } | { "type": "dimples", size: number, cells: number, radius: number, seed: number, } | { "type": "coin", size: number, } | { "type": "spots", size: number, count: number, seed: number, } | { "type": "noise", size: number, scale: number, octaves: number, seed: number, } | { "type": "slice", solid: SolidSpec, size: number, } | { "type": "upload", data: string, };

export type TextureSpec = { image: ImageSource, filter: Method, wrap: Wrap, m_t: TextureSurface, 
/**
 * The colours a procedural image's grey levels 0 and 1 become.
 */
colours: [Rgb, Rgb] | null, };

export type SolidSpec = { pattern: Solid, seed: number, scale: number, tint: Rgb, };

export type BumpSpec = { image: ImageSource, scale: number, wrap: Wrap, m_t: TextureSurface, repairs: BumpRepairs, };

export type BumpRepairs = { parallax: boolean, face_viewer: boolean, bump_shadows: boolean, back_side: boolean, };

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
fresnel: Medium, };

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

export type Method = "nearest" | "bilinear" | "mipmap" | "sat" | "reference";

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

export type Interpolation = "perspective" | "affine";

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
tangents_missing: number, parallax_lookups: number, shadow_marches: number, environment_lookups: number, 
/**
 * Background pixels that show the environment along their view ray.
 */
background_lookups: number, };

export type MappingScene = { object: MappingObject, 
/**
 * Absent: the object's own ([`MappingObject::default_tessellation`]).
 */
tessellation: number | null, orbit: Orbit, 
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
background: boolean, interpolation: Interpolation, cull_back_faces: boolean, };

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
tangents_missing: number, parallax_lookups: number, shadow_marches: number, environment_lookups: number, 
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
