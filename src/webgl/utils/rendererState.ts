import { Color, type WebGLRenderer, type WebGLRenderTarget } from 'three';

/**
 * What an off-screen pass (a capture, a reflection pass) may change on the renderer, saved so the
 * pass can put it back exactly, in one place — like three's `RendererUtils.saveRendererState`.
 */
export interface RendererState {
	renderTarget: WebGLRenderTarget | null;
	activeCubeFace: number;
	activeMipmapLevel: number;
	xrEnabled: boolean;
	shadowMapAutoUpdate: boolean;
	shadowMapNeedsUpdate: boolean;
	clearColor: Color;
	clearAlpha: number;
	autoClear: boolean;
	autoClearColor: boolean;
	autoClearDepth: boolean;
	autoClearStencil: boolean;
}

/** Saves the renderer's state into `state` (reused: no allocation per pass when one is passed). */
export function saveRendererState( renderer: WebGLRenderer, state: RendererState = createRendererState() ): RendererState {

	state.renderTarget = renderer.getRenderTarget();
	state.activeCubeFace = renderer.getActiveCubeFace();
	state.activeMipmapLevel = renderer.getActiveMipmapLevel();
	state.xrEnabled = renderer.xr.enabled;
	state.shadowMapAutoUpdate = renderer.shadowMap.autoUpdate;
	state.shadowMapNeedsUpdate = renderer.shadowMap.needsUpdate;
	renderer.getClearColor( state.clearColor );
	state.clearAlpha = renderer.getClearAlpha();
	state.autoClear = renderer.autoClear;
	state.autoClearColor = renderer.autoClearColor;
	state.autoClearDepth = renderer.autoClearDepth;
	state.autoClearStencil = renderer.autoClearStencil;
	return state;

}

/** Puts back what saveRendererState() saved. */
export function restoreRendererState( renderer: WebGLRenderer, state: RendererState ): void {

	renderer.setRenderTarget( state.renderTarget, state.activeCubeFace, state.activeMipmapLevel );
	renderer.xr.enabled = state.xrEnabled;
	renderer.shadowMap.autoUpdate = state.shadowMapAutoUpdate;
	renderer.shadowMap.needsUpdate = state.shadowMapNeedsUpdate;
	renderer.setClearColor( state.clearColor, state.clearAlpha );
	renderer.autoClear = state.autoClear;
	renderer.autoClearColor = state.autoClearColor;
	renderer.autoClearDepth = state.autoClearDepth;
	renderer.autoClearStencil = state.autoClearStencil;

}

export function createRendererState(): RendererState {

	return {
		renderTarget: null, activeCubeFace: 0, activeMipmapLevel: 0, xrEnabled: false,
		shadowMapAutoUpdate: true, shadowMapNeedsUpdate: false, clearColor: new Color(), clearAlpha: 1,
		autoClear: true, autoClearColor: true, autoClearDepth: true, autoClearStencil: true,
	};

}
