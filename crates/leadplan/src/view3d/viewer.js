// The 3-D plan page's viewer (leadplan, src/view3d/page.rs embeds it). It loads the vendored
// three.js from the page's own text (a blob: URL, so the page works offline from file://),
// builds the obstacles and the robot's shapes once, and moves the robot's meshes to each
// frame's poses. Drag to orbit, wheel to zoom. It logs nothing when it works; without WebGL
// it says so and leaves the three views below as the picture.
const DATA = JSON.parse(document.getElementById("plan-data").textContent);
const view = document.getElementById("view");
const slider = document.getElementById("t");
const button = document.getElementById("play");
const label = document.getElementById("label");

const source = document.getElementById("three-src").textContent;
const THREE = await import(URL.createObjectURL(new Blob([source], { type: "text/javascript" })));

function geometryOf(shape) {
  const d = shape.d;
  let g;
  if (shape.k === "box") g = new THREE.BoxGeometry(2 * d[0], 2 * d[1], 2 * d[2]);
  else if (shape.k === "sphere") g = new THREE.SphereGeometry(d[0], 24, 16);
  else if (shape.k === "cylinder") g = new THREE.CylinderGeometry(d[0], d[0], 2 * d[1], 24);
  else g = new THREE.CapsuleGeometry(d[0], 2 * d[1], 6, 16);
  // three.js builds cylinders and capsules along y; URDF's run along z.
  if (shape.k === "cylinder" || shape.k === "capsule") g.rotateX(Math.PI / 2);
  return g;
}

// A row-major 3 x 4 pose [r00 r01 r02 tx r10 ... tz] into a mesh's matrix.
function place(mesh, m) {
  mesh.matrix.set(m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8], m[9], m[10], m[11], 0, 0, 0, 1);
  mesh.matrixWorldNeedsUpdate = true;
}

// Asked first, so that a browser without WebGL gets the message, not three.js's errors.
const probe = document.createElement("canvas");
const hasWebGL = !!(probe.getContext("webgl2") || probe.getContext("webgl"));
let renderer = null;
if (hasWebGL) {
  try {
    renderer = new THREE.WebGLRenderer({ antialias: true });
  } catch (e) {
    renderer = null;
  }
}
if (!renderer) {
  view.textContent = "This browser has no WebGL: the three views below show the plan.";
} else {
  renderer.setSize(view.clientWidth, view.clientHeight);
  renderer.setPixelRatio(1);
  view.appendChild(renderer.domElement);
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0xfafafa);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x8a8a8a, 2.2));
  const sun = new THREE.DirectionalLight(0xffffff, 1.6);
  sun.position.set(3, -2, 5);
  scene.add(sun);

  for (const o of DATA.obstacles) {
    const mesh = new THREE.Mesh(geometryOf(o), new THREE.MeshLambertMaterial({ color: 0x9a9a9a }));
    mesh.matrixAutoUpdate = false;
    place(mesh, o.m);
    scene.add(mesh);
  }
  for (const m of DATA.markers) {
    const material = new THREE.MeshLambertMaterial({ color: m.c, transparent: m.o < 1, opacity: m.o, depthWrite: m.o >= 1 });
    const mesh = new THREE.Mesh(geometryOf(m), material);
    mesh.matrixAutoUpdate = false;
    place(mesh, m.m);
    scene.add(mesh);
  }
  const materials = DATA.colours.map((c) => new THREE.MeshLambertMaterial({ color: c }));
  // A robot shape with its own colour is a movable object's: it keeps that colour.
  const robot = DATA.robot.map((shape) => {
    const own = shape.c ? new THREE.MeshLambertMaterial({ color: shape.c }) : null;
    const mesh = new THREE.Mesh(geometryOf(shape), own || materials[0]);
    mesh.userData.own = own !== null;
    mesh.matrixAutoUpdate = false;
    scene.add(mesh);
    return mesh;
  });

  // The camera orbits the middle of everything drawn, z up.
  const lo = DATA.bounds[0], hi = DATA.bounds[1];
  const centre = new THREE.Vector3((lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2);
  const size = Math.max(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2], 0.1);
  const camera = new THREE.PerspectiveCamera(40, view.clientWidth / view.clientHeight, size / 100, size * 100);
  camera.up.set(0, 0, 1);
  let azimuth = -Math.PI / 3, elevation = 0.45, distance = 1.7 * size;
  function aim() {
    camera.position.set(
      centre.x + distance * Math.cos(elevation) * Math.cos(azimuth),
      centre.y + distance * Math.cos(elevation) * Math.sin(azimuth),
      centre.z + distance * Math.sin(elevation));
    camera.lookAt(centre);
    draw();
  }
  // One frame is drawn when something changed (a step, a drag, a zoom), not continuously:
  // a still page costs nothing, and software WebGL keeps up with the clock.
  let pending = false;
  function draw() {
    if (pending) return;
    pending = true;
    requestAnimationFrame(() => { pending = false; renderer.render(scene, camera); });
  }
  aim();
  let drag = null;
  renderer.domElement.addEventListener("pointerdown", (e) => { drag = [e.clientX, e.clientY]; });
  window.addEventListener("pointerup", () => { drag = null; });
  window.addEventListener("pointermove", (e) => {
    if (!drag) return;
    azimuth -= (e.clientX - drag[0]) * 0.01;
    elevation = Math.max(-1.5, Math.min(1.5, elevation + (e.clientY - drag[1]) * 0.01));
    drag = [e.clientX, e.clientY];
    aim();
  });
  renderer.domElement.addEventListener("wheel", (e) => {
    e.preventDefault();
    distance *= Math.exp(e.deltaY * 0.001);
    aim();
  }, { passive: false });

  // The transition configurations stay as faint marks in their segment's colour.
  const marks = DATA.colours.map((c) => new THREE.MeshLambertMaterial({ color: c, transparent: true, opacity: 0.18, depthWrite: false }));
  for (const frame of DATA.frames.filter((f) => f.t)) {
    DATA.robot.forEach((shape, s) => {
      const mesh = new THREE.Mesh(geometryOf(shape), marks[frame.s]);
      mesh.matrixAutoUpdate = false;
      place(mesh, frame.m[s]);
      scene.add(mesh);
    });
  }

  let i = 0, playing = DATA.frames.length > 1;
  slider.max = Math.max(DATA.frames.length - 1, 0);
  function show(k) {
    const frame = DATA.frames[k];
    if (!frame) return;
    i = k;
    robot.forEach((mesh, s) => { if (!mesh.userData.own) mesh.material = materials[frame.s]; place(mesh, frame.m[s]); });
    slider.value = k;
    label.textContent = frame.label;
    draw();
  }
  function setPlaying(p) { playing = p; button.textContent = p ? "Pause" : "Play"; }
  button.onclick = () => setPlaying(!playing);
  slider.oninput = () => { setPlaying(false); show(+slider.value); };
  robot.forEach((mesh) => { mesh.visible = DATA.frames.length > 0; });
  show(0);
  setPlaying(playing);
  // The clock steps the frames (as on the 2-D page).
  setInterval(() => { if (playing) show((i + 1) % DATA.frames.length); }, DATA.frame_ms);
}
