// The main entry's LocalCubemapGLTFPlugin (the cases: gltfProbeCases.ts).
import * as WebGL from 'three-local-cubemap';
import { describeGLTFPlugin } from './gltfProbeCases.js';

describeGLTFPlugin( 'three-local-cubemap', WebGL as never, 'LocalCubemapGLTFPlugin' );
