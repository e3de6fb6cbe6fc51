// The primary ray. The vertex shader interpolates the ray through the canvas
// (forward * focal + right * ratio * x + up * y, the thesis's 3.3 model), so the fragment
// shader only normalises it.

Ray sb_camera_ray(vec3 canvas_ray) {
  return Ray(u_eye, normalize(canvas_ray));
}
