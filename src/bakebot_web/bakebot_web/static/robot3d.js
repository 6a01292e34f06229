/* The PR2 drawn from its meshes: three.js + urdf-loader (npm, served under /vendor/), fed by
   /robot_description (GET /api/robot.urdf, meshes at /api/mesh/<i>) and /joint_states (the 'robot'
   events app.js receives; it calls window.bakebotRobot3d.update(frame)). */
import * as THREE from 'three';
import URDFLoader from 'urdf-loader';

const box = document.getElementById('robot-3d');
const state = {robot: null, loading: false, joints: {}, meshes: 0, meshesLoaded: 0};

function setStatus(s) { box.dataset.state = s; }

let renderer;
try {
  renderer = new THREE.WebGLRenderer({antialias: true, preserveDrawingBuffer: true});
} catch (err) {
  setStatus('no-webgl');
  throw err;
}
const W = 640, H = 420;
renderer.setSize(W, H);
renderer.setClearColor(0xf4f1ea);
box.appendChild(renderer.domElement);
renderer.domElement.setAttribute('aria-label', 'PR2 drawn from its URDF meshes');

const scene = new THREE.Scene();
const camera = new THREE.PerspectiveCamera(40, W / H, 0.05, 50);
camera.up.set(0, 0, 1);                 // ROS: z up
camera.position.set(2.6, -2.0, 1.7);
camera.lookAt(0.1, 0, 0.75);
scene.add(new THREE.HemisphereLight(0xffffff, 0x8a7f70, 2.2));
const sun = new THREE.DirectionalLight(0xffffff, 2.0);
sun.position.set(3, -2, 5);
scene.add(sun);
const grid = new THREE.GridHelper(4, 16, 0xb0a898, 0xd8d2c6);
grid.rotation.x = Math.PI / 2;          // the floor is the x-y plane
scene.add(grid);

function render() { renderer.render(scene, camera); }

async function loadRobot() {
  if (state.robot || state.loading) return;
  state.loading = true;
  setStatus('loading');
  try {
    const res = await fetch('/api/robot.urdf');
    if (!res.ok) { setStatus('waiting'); return; }
    const text = await res.text();
    const manager = new THREE.LoadingManager();
    const loader = new URDFLoader(manager);
    loader.parseCollision = false;
    const base = loader.loadMeshCb;
    loader.loadMeshCb = (path, mgr, material, done) => {
      state.meshes += 1;
      const shade = material || new THREE.MeshStandardMaterial({color: 0x9aa0a8, roughness: 0.7});
      base(path, mgr, shade, (mesh, err) => {
        if (mesh) state.meshesLoaded += 1;
        done(mesh, err);
      });
    };
    manager.onLoad = () => {
      box.dataset.meshes = String(state.meshesLoaded);
      setStatus('loaded');
      render();
    };
    const robot = loader.parse(text);
    scene.add(robot);
    state.robot = robot;
    box.dataset.links = String(Object.keys(robot.links).length);
    applyJoints();
    render();
  } catch (err) {
    setStatus('error');
    box.dataset.error = String(err);
  } finally {
    state.loading = false;
  }
}

function applyJoints() {
  const robot = state.robot;
  if (!robot) return;
  for (const [name, value] of Object.entries(state.joints)) {
    if (robot.joints[name]) robot.setJointValue(name, value);
  }
  render();
}

window.bakebotRobot3d = {
  update(frame) {
    if (!frame) return;
    if (!state.robot) loadRobot();
    if (frame.joints) { state.joints = frame.joints; applyJoints(); }
  },
};
loadRobot();
