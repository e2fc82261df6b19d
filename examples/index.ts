// The examples index: a card per example with its thumbnail (its golden image, made small by
// `npm run thumbnails`), what it shows, and direct links to its modes.
import { EXAMPLES } from './shared/catalogue.js';

/** public/ is the dev server's root (the index is at /examples/) and the built site's (the index at its root). */
const PUBLIC = import.meta.env.DEV ? '/' : './';

const list = document.getElementById( 'examples' ) as HTMLElement;
for ( const example of EXAMPLES ) {

	const modes = [
		...( example.baked ? [ { query: 'capture', label: 'capture live' } ] : [] ),
		...( example.modes ?? [] ),
	];
	const item = document.createElement( 'li' );
	item.innerHTML = `
		<a class="thumb" href="./${example.name}/"><img src="${PUBLIC}thumbnails/${example.name}.png" alt="" width="320" loading="lazy"></a>
		<div>
			<a class="title" href="./${example.name}/">${example.title}</a> <code>${example.name}</code>
			<div class="summary">${example.summary}</div>
			<div class="modes">${modes.map( ( m ) => `<a href="./${example.name}/?${m.query}">?${m.query}</a> ${m.label}` ).join( ' · ' )}</div>
			<details><summary>more</summary>${example.description}</details>
		</div>`;
	list.appendChild( item );

}
