// The part of three's bundled ktx-parse (examples/jsm/libs) the KTX2 tests use: an independent
// reader and writer to check src/core/files/ktx2.ts against. three ships no types for it.
declare module 'three/examples/jsm/libs/ktx-parse.module.js' {

	export interface KTX2Level { levelData: Uint8Array; uncompressedByteLength: number }
	export interface KTX2Sample {
		bitOffset: number; bitLength: number; channelType: number; samplePosition: number[]; sampleLower: number; sampleUpper: number;
	}
	export interface KTX2DataFormatDescriptor {
		vendorId: number; descriptorType: number; versionNumber: number; colorModel: number; colorPrimaries: number;
		transferFunction: number; flags: number; texelBlockDimension: number[]; bytesPlane: number[]; samples: KTX2Sample[];
	}
	export interface KTX2Container {
		vkFormat: number; typeSize: number; pixelWidth: number; pixelHeight: number; pixelDepth: number; layerCount: number;
		faceCount: number; levelCount: number; supercompressionScheme: number; levels: KTX2Level[];
		dataFormatDescriptor: KTX2DataFormatDescriptor[]; keyValue: Record<string, string | Uint8Array>; globalData: unknown;
	}
	export function read( data: Uint8Array ): KTX2Container;
	export function write( container: KTX2Container, options?: { keepWriter?: boolean } ): Uint8Array;
	/** r187's ktx-parse (0.7+); r170's has the class KTX2Container instead. */
	export const createDefaultContainer: ( () => KTX2Container ) | undefined;
	export const KTX2Container: ( new () => KTX2Container ) | undefined;

}
