// The WebGL runtime's host checks, without a browser: what a variant's manifest entry asks of
// the context (extensions, highp) decides whether the runtime tries it at all.
import assert from 'node:assert/strict';
import {test} from 'node:test';

import {variantHostLacks} from '../../runtime/web/shaderbake.js';

const dataVariant = {
  name: 'grid-glsl100es',
  host: {extensions: ['GL_OES_texture_float'], fragment_precision: 'highp'},
};
const plainVariant = {
  name: 'lite-glsl100es',
  host: {extensions: [], fragment_precision: 'highp when GL_FRAGMENT_PRECISION_HIGH, else mediump'},
};

function context(webglVersion, extensions, fragmentHighp = true) {
  return {webglVersion, fragmentHighp, hasExtension: (name) => extensions.includes(name)};
}

test('a data-texture variant needs OES_texture_float on WebGL 1, named as WebGL names it', () => {
  assert.equal(variantHostLacks(dataVariant, context(1, [])), 'needs OES_texture_float');
  assert.equal(variantHostLacks(dataVariant, context(1, ['OES_texture_float'])), '');
});

test('WebGL 2 has float textures built in', () => {
  assert.equal(variantHostLacks(dataVariant, context(2, [])), '');
});

test('a data-texture variant needs highp; a plain one falls back to mediump', () => {
  assert.match(variantHostLacks(dataVariant, context(1, ['OES_texture_float'], false)),
               /^needs highp in fragment shaders/);
  assert.equal(variantHostLacks(plainVariant, context(1, [], false)), '');
});
