function patches = make_octave_patches ()
% MAKE_OCTAVE_PATCHES: two volumes built with the Octave NURBS toolbox from
% nrbmak control nets: a rational quarter ring (exact circular arcs, quadratic
% in the angle) and a polynomial block glued to its u = 1 face, refined with
% interior knots and raised degrees. Used by test_octave.cpp.
  s = sqrt (0.5);
  % Quarter ring: u radial (r 1..2), v angular (0..90 deg), w axial (0..1).
  cw = zeros (4, 2, 3, 2);
  ang = [1 0; 1 1; 0 1];   % arc control directions
  wts = [1 s 1];
  for i = 1:2
    r = i;
    for j = 1:3
      for k = 1:2
        w = wts(j);
        cw(:, i, j, k) = [w * r * ang(j,1); w * r * ang(j,2); w * (k - 1); w];
      end
    end
  end
  ring = nrbmak (cw, {[0 0 1 1], [0 0 0 1 1 1], [0 0 1 1]});
  ring = nrbdegelev (ring, [1 0 1]);
  ring = nrbkntins (ring, {[0.3], [0.6], [0.5]});
  % Polynomial block above the ring along z: z in [1, 1.5], bent a little.
  cb = zeros (4, 2, 2, 2);
  for i = 1:2
    for j = 1:2
      for k = 1:2
        cb(:, i, j, k) = [i + 0.1 * k; j - 1 + 0.05 * i; 1 + 0.5 * (k - 1) + 0.02 * i * j; 1];
      end
    end
  end
  block = nrbmak (cb, {[0 0 1 1], [0 0 1 1], [0 0 1 1]});
  block = nrbdegelev (block, [1 2 1]);
  block = nrbkntins (block, {[0.25 0.5], [0.7], [0.4]});
  patches = [ring, block];
end
