// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers
//
// gallery_page.h: the fixed parts of the gallery's page (its style, the import map of the local
// three.js copy) and the viewer script (viewer.js) that `ricci_flow gallery` writes beside it.
// The viewer loads every `<div class="viewer" data-glb=FILE>` with three.js's GLTFLoader, frames
// the mesh, plays its animation (morph targets of shape and colour) and sets `data-loaded="true"`
// on the div after the first picture (`data-error` and a console error when the file cannot be
// loaded); `data-view` chooses the camera's direction and `data-lighting="none"` shows the vertex
// colours unlit (baked shading). With `?still` in the page's address every animation stands at its `data-still` time
// and is drawn once (the snapshots of doc/Ricci_flow/fig/ and the browser test).

#ifndef RICCI_FLOW_PROGRAM_GALLERY_PAGE_H
#define RICCI_FLOW_PROGRAM_GALLERY_PAGE_H

#include <string>

namespace ricci_flow_cli {

inline std::string gallery_page_head()
{
  return R"HTML(<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<title>Ricci_flow gallery</title>
<link rel="icon" href="data:,">
<style>
body { font-family: sans-serif; margin: 1.5em auto; max-width: 1100px; color: #222; background: #fff; }
h2 { border-bottom: 1px solid #ccc; margin-top: 1.8em; }
.panels { display: flex; flex-wrap: wrap; gap: 16px; align-items: flex-start; }
.panel { margin: 0; }
.panel figcaption { font-size: 0.85em; color: #555; max-width: 480px; }
.viewer { width: 480px; height: 360px; border: 1px solid #ddd; background: #fff; }
.panel img { display: block; max-width: 1060px; border: 1px solid #ddd; background: #fff; }
.panel[data-kind="image"] img[src$=".svg"] { width: 480px; }
.panel[data-kind="image"] img[src$="texture.png"] { width: 360px; }
.files { font-size: 0.8em; color: #666; }
.warning, .file-warning { color: #a00; }
</style>
<script type="importmap">
{ "imports": { "three": "./vendor/three/build/three.module.js", "three/addons/": "./vendor/three/examples/jsm/" } }
</script>
</head>
<body>
)HTML";
}

inline std::string gallery_page_tail(bool have_three)
{
  std::string t = "<script>if(location.protocol === 'file:') document.querySelector('.file-warning').hidden = false;</script>\n";
  if(have_three) t += "<script type=\"module\" src=\"viewer.js\"></script>\n";
  return t + "</body>\n</html>\n";
}

inline std::string gallery_viewer_script()
{
  return R"JS(// viewer.js, written by `ricci_flow gallery`: the 3D figures of the page (three.js, local copy)
import * as THREE from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

const still = new URLSearchParams(location.search).has('still');
const viewers = [];

function meanNormal(root) {
  const n = new THREE.Vector3();
  const a = new THREE.Vector3(), b = new THREE.Vector3(), c = new THREE.Vector3();
  root.traverse((o) => {
    if (!o.isMesh) return;
    const p = o.geometry.attributes.position, index = o.geometry.index;
    const count = index ? index.count : p.count;
    for (let i = 0; i + 2 < count; i += 3) {
      const i0 = index ? index.getX(i) : i, i1 = index ? index.getX(i + 1) : i + 1, i2 = index ? index.getX(i + 2) : i + 2;
      a.fromBufferAttribute(p, i0); b.fromBufferAttribute(p, i1); c.fromBufferAttribute(p, i2);
      b.sub(a); c.sub(a);
      n.add(b.cross(c));
    }
  });
  return n.lengthSq() > 0 ? n.normalize() : new THREE.Vector3(0, 0, 1);
}

function setup(el) {
  const width = el.clientWidth || 480, height = el.clientHeight || 360;
  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(still ? 1 : Math.min(window.devicePixelRatio || 1, 2));
  renderer.setSize(width, height);
  renderer.setClearColor(0xffffff, 1);
  el.appendChild(renderer.domElement);
  const scene = new THREE.Scene();
  scene.add(new THREE.HemisphereLight(0xffffff, 0x777777, 2.2));
  const camera = new THREE.PerspectiveCamera(30, width / height, 1e-4, 1e4);
  const light = new THREE.DirectionalLight(0xffffff, 1.6);
  light.position.set(0.5, 1, 1);
  camera.add(light);
  scene.add(camera);
  const controls = new OrbitControls(camera, renderer.domElement);
  const v = { el, renderer, scene, camera, controls, mixer: null, clock: new THREE.Clock(), loaded: false };
  const draw = () => { renderer.render(scene, camera); };
  controls.addEventListener('change', () => { if (still || !v.mixer) draw(); });
  new GLTFLoader().load(el.dataset.glb, (gltf) => {
    const root = gltf.scene;
    root.traverse((o) => {
      if (o.isMesh && el.dataset.lighting === 'none') // (baked shading: the colours as they are)
        o.material = new THREE.MeshBasicMaterial({ vertexColors: true, map: o.material.map || null });
      if (o.isMesh) {
        o.material.side = THREE.DoubleSide;
        o.material.polygonOffset = true; // the lines on the surface stay in front of it
        o.material.polygonOffsetFactor = 1;
        o.material.polygonOffsetUnits = 1;
        if ('metalness' in o.material) { o.material.metalness = 0; o.material.roughness = 0.8; }
      }
    });
    scene.add(root);
    if (gltf.animations.length > 0) {
      v.mixer = new THREE.AnimationMixer(root);
      for (const clip of gltf.animations) {
        const action = v.mixer.clipAction(clip);
        if (still) { action.setLoop(THREE.LoopOnce, 1); action.clampWhenFinished = true; } // (the end is the last frame)
        action.play();
      }
      if (still) v.mixer.setTime(parseFloat(el.dataset.still || '0'));
    }
    // the camera along the mean normal (or 45 degrees off it), at the distance that fits every
    // frame of the animation (the morph targets) into the picture
    root.updateMatrixWorld(true);
    const box = new THREE.Box3();
    const points = [];
    root.traverse((o) => {
      if (!o.isMesh) return;
      const g = o.geometry, base = g.attributes.position;
      const targets = [null].concat(g.morphAttributes.position || []);
      for (const m of targets)
        for (let i = 0; i < base.count; ++i) {
          const q = new THREE.Vector3().fromBufferAttribute(base, i);
          if (m) {
            const d = new THREE.Vector3().fromBufferAttribute(m, i);
            if (g.morphTargetsRelative) q.add(d); else q.copy(d);
          }
          q.applyMatrix4(o.matrixWorld);
          box.expandByPoint(q);
          points.push(q);
        }
    });
    const centre = box.getCenter(new THREE.Vector3());
    // (closed surfaces, whose mean normal is 0: "front" along +z with y up, "tilted" 50 degrees
    // from +z towards -y)
    const n = el.dataset.view === 'front' || el.dataset.view === 'tilted' ? new THREE.Vector3(0, 0, 1) : meanNormal(root);
    if (el.dataset.view === 'tilted') n.set(0, -Math.sin(THREE.MathUtils.degToRad(50)), Math.cos(THREE.MathUtils.degToRad(50)));
    const side = Math.abs(n.y) < 0.9 ? new THREE.Vector3(0, 1, 0) : new THREE.Vector3(1, 0, 0);
    const up = side.clone().sub(n.clone().multiplyScalar(side.dot(n))).normalize();
    const direction = el.dataset.view === 'oblique' ? n.clone().sub(up).normalize() : n.clone();
    if (el.dataset.view === 'oblique') up.copy(n.clone().add(up).normalize());
    const right = up.clone().cross(direction).normalize();
    // (every point in the picture, in perspective: a point nearer the camera looks larger)
    const t = Math.tan(THREE.MathUtils.degToRad(camera.fov / 2));
    let distance = 1e-9;
    for (const p of points) {
      const c = p.clone().sub(centre), near = c.dot(direction);
      distance = Math.max(distance, Math.abs(c.dot(up)) / t + near, Math.abs(c.dot(right)) / (t * camera.aspect) + near);
    }
    distance *= 1.08;
    camera.up.copy(up);
    camera.position.copy(centre).add(direction.clone().multiplyScalar(distance));
    camera.near = distance / 100; camera.far = distance * 100;
    camera.updateProjectionMatrix();
    controls.target.copy(centre);
    controls.update();
    draw();
    v.loaded = true;
    el.dataset.loaded = 'true';
    if (viewers.every((w) => w.loaded)) document.body.dataset.viewersLoaded = 'true';
  }, undefined, (error) => {
    el.dataset.error = String(error && error.message ? error.message : error);
    el.textContent = 'could not load ' + el.dataset.glb + ': ' + el.dataset.error;
    console.error('gallery: could not load ' + el.dataset.glb + ': ' + el.dataset.error);
  });
  return v;
}

for (const el of document.querySelectorAll('.viewer')) viewers.push(setup(el));
if (viewers.length === 0) document.body.dataset.viewersLoaded = 'true';
if (!still) {
  const tick = () => {
    for (const v of viewers) {
      if (!v.loaded || !v.mixer) continue;
      const r = v.el.getBoundingClientRect();
      const dt = v.clock.getDelta();
      if (r.bottom < 0 || r.top > window.innerHeight) continue;
      v.mixer.update(dt);
      v.renderer.render(v.scene, v.camera);
    }
    requestAnimationFrame(tick);
  };
  requestAnimationFrame(tick);
}
)JS";
}

} // namespace ricci_flow_cli

#endif // RICCI_FLOW_PROGRAM_GALLERY_PAGE_H
